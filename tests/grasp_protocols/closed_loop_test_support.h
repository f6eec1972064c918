// The closed_loop controller plugin, configured and begun, for tests that drive it with
// hand-made detections.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>

#include "ggtwin/controller.h"
#include "ggtwin/plugin_registry.h"

namespace ggtwin::test {

inline std::shared_ptr<Controller> closed_loop(const std::string& yaml = "{}") {
  static const PluginRegistry registry = PluginRegistry::discover();
  const auto* p = registry.find("closed_loop");
  if (p == nullptr) throw std::runtime_error("closed_loop plugin not found");
  auto c = std::dynamic_pointer_cast<Controller>(p->create());
  PluginContext ctx;
  ctx.role = "controller";
  ctx.params = Params::from_yaml(yaml, "closed_loop_test.yaml");
  c->configure(ctx);
  c->begin_attempt(1);
  return c;
}

// One cycle with the tool 0.3 m up, pointing down, the fingers 70 mm open, and `d` as
// the cycle's new detection.
inline ControlCommand see(Controller& c, const Detection& d, double t_s) {
  Observation obs;
  obs.time_s = t_s;
  obs.T_base_tool.translation() = Eigen::Vector3d(0.45, 0.0, 0.3);
  obs.T_base_tool.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  obs.gripper.width_m = 0.07;
  obs.gripper.max_width_m = 0.2;
  obs.detection = &d;
  return c.update(obs);
}

}  // namespace ggtwin::test
