// The centre of the plateau a quality peak sits on. On an object wider than it is
// hard to grasp (a ball, a mug's body), Q is nearly flat over the whole object and its
// maximum lands anywhere on it; the middle of the flat region is the grasp the map
// actually supports.
#pragma once

#include <vector>

namespace ggtwin {

struct PlateauCentre {
  int row = 0, col = 0;
  int pixels = 0;  // size of the plateau
};

// Plateaus of one map, found one peak at a time (strongest first), remembering which
// pixels each covered.
class QualityPlateaus {
 public:
  QualityPlateaus(const float* q, int rows, int cols);
  // The plateau is the 4-connected region around (row, col) where q >= fraction *
  // q(row, col). Returns its centroid, rounded, if that pixel lies on the plateau, else
  // (row, col) unchanged: a ring-shaped or curved plateau's centroid falls off it.
  // A peak outside the map gives itself and 0 pixels.
  PlateauCentre centre(int row, int col, float fraction);
  // Whether (row, col) lies on a plateau found so far.
  [[nodiscard]] bool covered(int row, int col) const;

 private:
  const float* q_;
  int rows_, cols_;
  std::vector<int> label_;  // 0 = on no plateau yet, k = the k-th plateau
  int plateaus_ = 0;
};

}  // namespace ggtwin
