#include "ggtwin/sim/kinematic_error.h"

#include <memory>

namespace ggtwin::sim {

void add_kinematic_error(ControlLoop& loop, const Eigen::Matrix3d& I_plus_C,
                         PoseFeedback feedback) {
  struct State {
    Eigen::Matrix3d I_plus_C;
    double period_s;
    Eigen::Vector3d believed_minus_real_m = Eigen::Vector3d::Zero();  // `commanded` only
  };
  auto state = std::make_shared<State>(State{I_plus_C, loop.period_s()});
  if (feedback == PoseFeedback::commanded) {
    loop.add_frame_hook([state](DepthFrame& frame) {
      frame.T_base_camera.translation() += state->believed_minus_real_m;
    });
    loop.add_observation_hook([state](Observation& obs) {
      obs.T_base_tool.translation() += state->believed_minus_real_m;
    });
  }
  loop.add_command_hook([state, feedback](ControlCommand& c) {
    if (c.motion != MotionKind::velocity) return;
    const Eigen::Vector3d v_commanded = c.v_base_tool.linear_mps;
    c.v_base_tool.linear_mps = state->I_plus_C.transpose() * v_commanded;
    if (feedback == PoseFeedback::commanded)
      state->believed_minus_real_m += (v_commanded - c.v_base_tool.linear_mps) * state->period_s;
  });
}

}  // namespace ggtwin::sim
