// The depth frames the detector was given in one attempt, each with its best grasp,
// kept small for viewing: at most 160 px wide and 8-bit (0: no depth; 1..255 from the
// frame's nearest to farthest valid depth). The twin keeps them in its evidence
// (attempt_replay.h), a real run in frames/jobJ_K.json for every attempt.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/depth_frame.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin::sim {

class DecisionFrames {
 public:
  // A frame the detector was given at attempt time t_s, and what it found (null: none).
  void add(double t_s, const DepthFrame& frame, const Detection* detection);
  [[nodiscard]] bool empty() const { return frames_.empty(); }
  // [{"t_s", "width", "height", "near_m", "far_m", "depth8" (base64), "grasp":
  //   [u, v, angle_rad, width_px] in the small image's pixels, or null}].
  [[nodiscard]] nlohmann::json to_json() const;
  // Writes FRAMES_DIR/jobJ_K.json ({"frames": to_json()}) and returns
  // "frames/jobJ_K.json", or "" where there is no frame or no folder.
  std::string save(const std::filesystem::path& frames_dir, std::int64_t job,
                   int attempt_in_job) const;

 private:
  struct Frame {
    double t_s = 0.0;
    int width = 0, height = 0;
    double near_m = 0.0, far_m = 0.0;
    std::vector<std::uint8_t> depth8;
    std::optional<std::array<double, 4>> grasp;  // u, v, angle, width in the small image
  };
  std::vector<Frame> frames_;
};

}  // namespace ggtwin::sim
