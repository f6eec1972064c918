#include "decision_frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ggtwin/atomic_file.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

double rounded(double v, double step) {
  return std::isfinite(v) ? std::round(v / step) * step : 0.0;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

}  // namespace

void DecisionFrames::add(double t_s, const DepthFrame& frame, const Detection* detection) {
  const DepthImage& d = frame.image;
  if (d.empty()) return;
  // Only the pixels kept are read: this runs on every frame of every attempt, kept or not.
  const int step = std::max(1, (d.width + 159) / 160);
  Frame f;
  f.t_s = t_s;
  f.width = d.width / step;
  f.height = d.height / step;
  std::vector<float> z(static_cast<std::size_t>(f.width) * f.height);
  float near_m = std::numeric_limits<float>::infinity(), far_m = 0.0f;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const float v = d.at(r * step, c * step);
      z[static_cast<std::size_t>(r) * f.width + c] = v;
      if (DepthImage::valid(v)) {
        near_m = std::min(near_m, v);
        far_m = std::max(far_m, v);
      }
    }
  if (!(far_m > 0.0f)) return;
  f.near_m = near_m;
  f.far_m = far_m;
  const float span = std::max(far_m - near_m, 1e-3f);
  f.depth8.resize(z.size(), 0);
  for (std::size_t i = 0; i < z.size(); ++i)
    if (DepthImage::valid(z[i]))
      f.depth8[i] = static_cast<std::uint8_t>(1 + std::lround(254.0f * (z[i] - near_m) / span));
  if (detection != nullptr && !detection->image_grasps.empty()) {
    const ImageGrasp& g = detection->image_grasps.front();
    f.grasp = {g.u_px / step, g.v_px / step, g.angle_rad, g.width_px / step};
  }
  frames_.push_back(std::move(f));
}

Json DecisionFrames::to_json() const {
  Json frames = Json::array();
  for (const Frame& f : frames_) {
    Json grasp = nullptr;
    if (f.grasp)
      grasp = {rounded((*f.grasp)[0], 0.01), rounded((*f.grasp)[1], 0.01),
               rounded((*f.grasp)[2], 1e-4), rounded((*f.grasp)[3], 0.01)};
    frames.push_back({{"t_s", rounded(f.t_s, 1e-6)},
                      {"width", f.width},
                      {"height", f.height},
                      {"near_m", rounded(f.near_m, 1e-5)},
                      {"far_m", rounded(f.far_m, 1e-5)},
                      {"depth8", base64(f.depth8)},
                      {"grasp", std::move(grasp)}});
  }
  return frames;
}

std::string DecisionFrames::save(const std::filesystem::path& frames_dir, std::int64_t job,
                                 int attempt_in_job) const {
  if (frames_.empty() || frames_dir.empty()) return {};
  const std::string name =
      "job" + std::to_string(job) + "_" + std::to_string(attempt_in_job) + ".json";
  write_text_atomically(frames_dir / name, Json{{"frames", to_json()}}.dump() + "\n");
  return "frames/" + name;
}

}  // namespace ggtwin::sim
