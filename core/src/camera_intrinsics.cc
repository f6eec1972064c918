#include "ggtwin/camera_intrinsics.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "ggtwin/error.h"

namespace ggtwin {

Eigen::Vector3d CameraIntrinsics::deproject(double u_px, double v_px, double z_m) const {
  return {(u_px - cx) * z_m / fx, (v_px - cy) * z_m / fy, z_m};
}

Eigen::Vector2d CameraIntrinsics::project(const Eigen::Vector3d& p_camera_m) const {
  return {fx * p_camera_m.x() / p_camera_m.z() + cx, fy * p_camera_m.y() / p_camera_m.z() + cy};
}

namespace {
double number_field(const nlohmann::json& j, std::initializer_list<const char*> names,
                    const std::string& file) {
  for (const char* n : names) {
    if (j.contains(n)) {
      if (!j[n].is_number()) throw InputError(file + ": field '" + n + "' is not a number");
      return j[n].get<double>();
    }
  }
  throw InputError(file + ": missing field '" + *names.begin() + "'");
}
}  // namespace

CameraIntrinsics load_intrinsics_json(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file + ": cannot open intrinsics file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (j.contains("intrinsics") && j["intrinsics"].is_object()) j = j["intrinsics"];
  CameraIntrinsics K;
  K.fx = number_field(j, {"fx"}, file);
  K.fy = number_field(j, {"fy"}, file);
  K.cx = number_field(j, {"cx", "ppx"}, file);
  K.cy = number_field(j, {"cy", "ppy"}, file);
  K.width = static_cast<int>(number_field(j, {"width"}, file));
  K.height = static_cast<int>(number_field(j, {"height"}, file));
  for (const char* key : {"coeffs", "distortion", "distortion_coeffs"}) {
    if (j.contains(key) && j[key].is_array()) {
      for (std::size_t i = 0; i < K.distortion.size() && i < j[key].size(); ++i) {
        if (!j[key][i].is_number()) throw InputError(file + ": '" + key + "' holds a non-number");
        K.distortion[i] = j[key][i].get<double>();
      }
    }
  }
  if (!K.valid()) throw InputError(file + ": intrinsics must have positive fx, fy, width, height");
  return K;
}

}  // namespace ggtwin

namespace ggtwin {
CameraIntrinsics sr300_intrinsics(int width, int height) {
  CameraIntrinsics K;
  const double sx = width / 640.0, sy = height / 480.0;
  K.fx = 472.950256347656 * sx;
  K.fy = 472.950256347656 * sy;
  K.cx = (310.209411621094 + 0.5) * sx - 0.5;
  K.cy = (245.262771606445 + 0.5) * sy - 0.5;
  K.width = width;
  K.height = height;
  return K;
}
}  // namespace ggtwin
