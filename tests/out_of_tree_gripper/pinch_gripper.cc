// Gripper "pinch_gripper": a twin plugin for a pinch gripper whose one current-limited
// motor drives both fingers through a lead screw (the right finger mimics the left in
// the URDF), built outside the ggtwin tree against the installed headers only.
// Everything Bullet-level comes from the installed twin API: the spec (gripper_spec.h),
// each side's half-opening (finger_side.h), the pads' touch sense (pad_contacts.h) and
// the robot's motors (robot_multibody.h).
//
// A screw that cannot be back-driven (the opening held once the pads touch) was tried
// here and refused by `ggtwin gripper check`: the hold kept the squeeze of the impact,
// 27-47 N per pad where 5-30 N was asked.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "ggtwin/gripper_spec.h"
#include "ggtwin/sim/finger_side.h"
#include "ggtwin/sim/hand_mount.h"
#include "ggtwin/sim/pad_contacts.h"
#include "ggtwin/sim/physics_world.h"

namespace {

using ggtwin::sim::FingerSide;

class PinchGripper final : public ggtwin::Gripper {
 public:
  ~PinchGripper() override { release(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    world_ = dynamic_cast<ggtwin::sim::PhysicsWorld*>(ctx.world);
    if (world_ == nullptr)
      throw ggtwin::ConfigError(p.mark().str() + ": pinch_gripper needs the sim_world world");
    const auto path =
        p.get_path("description", ggtwin::kRequired, "the gripper spec (pinch/gripper.yaml)");
    try {
      spec_ = ggtwin::load_gripper_spec(path);
    } catch (const ggtwin::InputError& e) {
      p.fail("description", e.what());
    }
    // The robot sim_arm spawned (`ggtwin gripper check` spawns the hand alone as "hand").
    robot_name_ = p.get_string("robot", "mico", "the robot whose fingers to drive");
    robot_ = world_->robot(robot_name_);
    if (!robot_)
      throw ggtwin::ConfigError(p.mark().str() + ": pinch_gripper found no robot '" + robot_name_ +
                                "': the arm role must be sim_arm");
    const auto& model = robot_->model();
    try {
      for (int k = 0; k < 2; ++k)
        side_[static_cast<std::size_t>(k)].emplace(
            model, spec_.finger_joints[static_cast<std::size_t>(k)],
            spec_.pad_links[static_cast<std::size_t>(k)], spec_.tool_link);
      pads_.emplace(*world_, *robot_,
                    std::array<int, 2>{side_[0]->pad_link(), side_[1]->pad_link()});
    } catch (const ggtwin::InputError& e) {
      p.fail("description", e.what());
    }
    if (side_[0]->motor_dof() != side_[1]->motor_dof())
      p.fail("description",
             "pinch_gripper drives one lead screw: the right finger must mimic the left");
    force_n_ = p.get_double("force_limit_n", spec_.grip_force_n, "the screw's force per finger");
    if (!(force_n_ > 0.0 && force_n_ <= spec_.datasheet.max_force_n))
      p.fail("force_limit_n", "must be in (0, the datasheet's highest force]");
    for (const auto& s : side_) {
      robot_->set_link_friction(s->pad_link(), spec_.datasheet.pad_friction);
      robot_->set_link_spinning_friction(s->pad_link(), 0.005);  // a rubber pad's patch
    }
    // Start open.
    const int dof = side_[0]->motor_dof();
    Eigen::VectorXd q = robot_->positions();
    q[dof] = side_[0]->motor_for(0.5 * spec_.datasheet.stroke_m);
    robot_->set_positions(model.with_mimics(q));
    target_m_ = opening_m_ = spec_.datasheet.stroke_m;
    configured_force_n_ = force_n_;
    // The lift test and the FCL checks plan with these: the pads, the tool point and the
    // palm (the hand's links from its root down to the tool link).
    world_->set_robot_hand(robot_name_, {spec_.finger_joints[0], spec_.finger_joints[1],
                                         spec_.pad_links[0], spec_.pad_links[1], spec_.tool_link,
                                         ggtwin::sim::hand_root_link(spec_.urdf)});
    participant_ = world_->add_participant("pinch_gripper", [this](double dt) { step(dt); });
  }
  void cleanup() override { release(); }

  // Called from the control loop's thread while the world steps: every member the step
  // writes is read under the mutex.
  [[nodiscard]] ggtwin::GripperState state() const override {
    std::lock_guard lock(mutex_);
    return {opening_m_, spec_.datasheet.stroke_m, touch_[0].contact || touch_[1].contact,
            0.5 * (touch_[0].force_n + touch_[1].force_n)};
  }
  [[nodiscard]] ggtwin::GripperGeometry geometry() const override {
    ggtwin::GripperGeometry g = spec_.geometry();
    g.grip_force_n = configured_force_n_;  // fixed once configured; commands change force_n_
    return g;
  }
  void command_velocity(double rate_mps) override {
    std::lock_guard lock(mutex_);
    velocity_mode_ = true;
    rate_mps_ = std::clamp(rate_mps, -max_rate(), max_rate());
  }
  void command_width(double width_m, double force_limit_n) override {
    std::lock_guard lock(mutex_);
    velocity_mode_ = false;
    target_m_ = std::clamp(width_m, 0.0, spec_.datasheet.stroke_m);
    if (force_limit_n > 0.0) force_n_ = std::min(force_limit_n, spec_.datasheet.max_force_n);
  }

 private:
  [[nodiscard]] double max_rate() const { return spec_.datasheet.max_speed_mps; }

  // One physics step: sense the pads, then set the screw's rate and force.
  void step(double dt_s) {
    std::lock_guard lock(mutex_);
    touch_ = pads_->sense(dt_s);
    const FingerSide& s = *side_[0];
    const int dof = s.motor_dof();
    const double q = robot_->positions()[dof];
    opening_m_ = 2.0 * s.half_opening(q);
    double rate = velocity_mode_ ? rate_mps_ : 20.0 * (target_m_ - opening_m_);
    rate = std::clamp(rate, -max_rate(), max_rate());
    const bool closing = rate < 0.0, touching = touch_[0].contact || touch_[1].contact;
    // A current-limited motor at stall pushes at its force limit. Bullet's velocity motor
    // reaches its effort limit only while its target is out of reach, so a closing
    // finger that touches asks for far more speed than it can make.
    if (closing && touching) rate = -10.0 * max_rate();
    const double lever = s.lever(q);
    robot_->set_motor(dof, 0.5 * rate / lever, 2.0 * force_n_ * std::abs(lever), dt_s);
  }
  void release() {
    if (world_ == nullptr) return;
    world_->remove_participant(participant_);
    world_ = nullptr;
    pads_.reset();
    robot_.reset();
  }

  mutable std::mutex mutex_;
  ggtwin::sim::PhysicsWorld* world_ = nullptr;
  std::shared_ptr<ggtwin::sim::RobotMultiBody> robot_;
  std::string robot_name_;
  ggtwin::GripperSpec spec_;
  std::array<std::optional<FingerSide>, 2> side_;
  std::optional<ggtwin::sim::PadContacts> pads_;
  std::array<ggtwin::sim::PadReading, 2> touch_{};
  double configured_force_n_ = 20.0, force_n_ = 20.0, target_m_ = 0.0, rate_mps_ = 0.0,
         opening_m_ = 0.0;
  bool velocity_mode_ = false;
  int participant_ = 0;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(PinchGripper, "pinch_gripper", "gripper",
                       "a lead-screw pinch gripper (example of a twin gripper built out of tree)")
