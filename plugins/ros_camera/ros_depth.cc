#include "ros_depth.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "ggtwin/error.h"

namespace ggtwin::ros_bridge {

DepthImage depth_from_image(const sensor_msgs::Image& msg, double unit_m) {
  const bool u16 = msg.encoding == "16UC1" || msg.encoding == "mono16";
  const bool f32 = msg.encoding == "32FC1";
  if (!u16 && !f32) {
    throw InputError("ros_camera: depth encoding '" + msg.encoding +
                     "' is not supported (16UC1 or 32FC1)");
  }
  const std::size_t px = u16 ? 2 : 4;
  const auto w = static_cast<std::size_t>(msg.width);
  const auto h = static_cast<std::size_t>(msg.height);
  if (w == 0 || h == 0 || msg.step < w * px || msg.data.size() < msg.step * h) {
    throw InputError("ros_camera: depth image of " + std::to_string(w) + "x" + std::to_string(h) +
                     " with step " + std::to_string(msg.step) + " and " +
                     std::to_string(msg.data.size()) + " bytes is malformed");
  }
  // Byte order of the sender vs ours (x86 and ARM hosts are little-endian).
  const bool swap = msg.is_bigendian != 0;
  DepthImage img(static_cast<int>(w), static_cast<int>(h));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t r = 0; r < h; ++r) {
    const std::uint8_t* row = msg.data.data() + r * msg.step;
    for (std::size_t c = 0; c < w; ++c) {
      const std::uint8_t* p = row + c * px;
      float m = 0.0f;
      if (u16) {
        const auto v = static_cast<std::uint16_t>(swap ? (p[0] << 8) | p[1] : (p[1] << 8) | p[0]);
        m = static_cast<float>(v * unit_m);
      } else {
        std::uint8_t b[4] = {p[0], p[1], p[2], p[3]};
        if (swap) {
          std::swap(b[0], b[3]);
          std::swap(b[1], b[2]);
        }
        std::memcpy(&m, b, 4);
      }
      img.at(static_cast<int>(r), static_cast<int>(c)) = (std::isfinite(m) && m > 0.0f) ? m : nan;
    }
  }
  return img;
}

CameraIntrinsics intrinsics_from_info(const sensor_msgs::CameraInfo& info) {
  CameraIntrinsics in;
  in.fx = info.K[0];
  in.cx = info.K[2];
  in.fy = info.K[4];
  in.cy = info.K[5];
  in.width = static_cast<int>(info.width);
  in.height = static_cast<int>(info.height);
  for (std::size_t i = 0; i < 5 && i < info.D.size(); ++i) in.distortion[i] = info.D[i];
  if (!in.valid()) throw InputError("ros_camera: camera_info has no valid intrinsics (K, size)");
  return in;
}

}  // namespace ggtwin::ros_bridge
