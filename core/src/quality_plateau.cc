#include "ggtwin/quality_plateau.h"

#include <cmath>
#include <cstddef>

namespace ggtwin {

QualityPlateaus::QualityPlateaus(const float* q, int rows, int cols)
    : q_(q),
      rows_(rows),
      cols_(cols),
      label_(rows > 0 && cols > 0 ? static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)
                                  : 0,
             0) {}

bool QualityPlateaus::covered(int row, int col) const {
  if (row < 0 || col < 0 || row >= rows_ || col >= cols_) return false;
  return label_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
                static_cast<std::size_t>(col)] != 0;
}

PlateauCentre QualityPlateaus::centre(int row, int col, float fraction) {
  PlateauCentre out{row, col, 0};
  if (q_ == nullptr || row < 0 || col < 0 || row >= rows_ || col >= cols_) return out;
  const auto at = [this](int r, int c) {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(c);
  };
  const int id = ++plateaus_;
  const float floor = fraction * q_[at(row, col)];
  std::vector<int> stack{static_cast<int>(at(row, col))};
  label_[at(row, col)] = id;
  double sum_r = 0.0, sum_c = 0.0;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int r = i / cols_, c = i % cols_;
    sum_r += r;
    sum_c += c;
    ++out.pixels;
    const int next[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= rows_ || n[1] >= cols_) continue;
      const std::size_t j = at(n[0], n[1]);
      if (label_[j] == id || !(q_[j] >= floor)) continue;
      label_[j] = id;
      stack.push_back(static_cast<int>(j));
    }
  }
  const int cr = static_cast<int>(std::lround(sum_r / out.pixels));
  const int cc = static_cast<int>(std::lround(sum_c / out.pixels));
  if (label_[at(cr, cc)] == id) {
    out.row = cr;
    out.col = cc;
  }
  return out;
}

}  // namespace ggtwin
