// Gripper "sim_gripper": the fingers of the robot sim_arm spawned (the world hands it
// over by the name `robot`; configure the arm first), as a gripper spec describes them
// (`description`; none: the KG-2's). Each distinct driving joint gets a velocity motor
// whose impulse per step puts force_limit * dt on each pad it drives, so a closing
// finger stalls on an object at the force limit and keeps squeezing at it (the paper's
// fingers are compliant); a side's half-opening comes from the kinematics (finger_side.h:
// exactly q for a sliding KG-2 finger), the opening is their sum. The pads carry torsional
// friction (`finger_spinning_friction_m`); a finger touching an object may follow it in at
// `press_rate_mps`, faster than it closes freely. `non_backdrivable: true` adds a ratchet: while
// closing, neither finger gives back opening it has made. It was the cure for grips the
// world's solver did not converge at 50 iterations; at 200 the force-limited squeeze
// alone held more (static household 87 + 81 of 240 against 82 + 69 with the ratchet).
// Contact and grip force come from the pads' contact manifolds of the previous physics
// step (pad_contacts.h); their points persist until the bodies drift
// `pad_contact_breaking_m` apart (see NOTES.md, "Grips lost in mid-lift").
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "ggtwin/gripper_spec.h"
#include "ggtwin/sim/finger_shape.h"
#include "ggtwin/sim/finger_side.h"
#include "ggtwin/sim/hand_mount.h"
#include "ggtwin/sim/pad_contacts.h"
#include "ggtwin/sim/physics_world.h"

namespace {

using ggtwin::sim::PhysicsWorld;

class SimGripper final : public ggtwin::Gripper {
 public:
  ~SimGripper() override { release(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    auto* world = dynamic_cast<PhysicsWorld*>(ctx.world);
    if (world == nullptr) {
      throw ggtwin::ConfigError(p.mark().str() + ": sim_gripper (role '" + ctx.role +
                                "') needs a physics world such as " +
                                (ctx.world == nullptr
                                     ? "sim_world, and the scenario has no world role"
                                     : "sim_world; the world role's plugin is not one"));
    }
    // A gripper spec (gripper_spec.h) names the fingers and gives the datasheet's
    // limits; without one the keys below default to the KG-2 of robots/mico_kg2.urdf.
    std::optional<ggtwin::GripperSpec> spec;
    if (const auto path = p.get_path_opt(
            "description", "the gripper spec (robots/<name>/gripper.yaml); none: the KG-2")) {
      try {
        spec = ggtwin::load_gripper_spec(*path);
      } catch (const ggtwin::InputError& e) {
        p.fail("description", e.what());
      }
    }
    const std::string robot_name =
        p.get_string("robot", "mico", "the robot whose fingers to drive (sim_arm's robot_name)");
    robot_ = world->robot(robot_name);
    if (!robot_) {
      throw ggtwin::ConfigError(p.mark().str() + ": sim_gripper (role '" + ctx.role +
                                "') found no robot '" + robot_name +
                                "' in the world: the arm role must be sim_arm (it spawns it)");
    }
    const auto& model = robot_->model();
    const std::string left = p.get_string(
        "left_finger_joint", spec ? spec->finger_joints[0] : "finger_joint_1",
        {"the URDF joint that drives the left finger", "the spec's, or finger_joint_1"});
    const std::string right =
        p.get_string("right_finger_joint", spec ? spec->finger_joints[1] : "finger_joint_2",
                     {"the URDF joint that drives the right finger (may mimic the left)",
                      "the spec's, or finger_joint_2"});
    const std::string tool_link =
        p.get_string("tool_link", spec ? spec->tool_link : "tool_frame",
                     {"the link between the fingertips", "the spec's, or tool_frame"});
    int finger_joint[2] = {-1, -1};
    for (int k = 0; k < 2; ++k) {
      const char* key = k == 0 ? "left_finger_joint" : "right_finger_joint";
      const std::string& name = k == 0 ? left : right;
      try {
        finger_joint[k] = model.joint_index(name);
        // The pad is the joint's child unless the spec names the link.
        side_.emplace_back(model, name, spec ? spec->pad_links[static_cast<std::size_t>(k)] : "",
                           tool_link);
      } catch (const ggtwin::InputError& e) {
        p.fail(key, e.what());
      }
      link_[k] = side_[static_cast<std::size_t>(k)].pad_link();
    }
    // Motors: one per distinct driving dof; a right finger mimicking the left shares it.
    for (int k = 0; k < 2; ++k) {
      const int dof = side_[static_cast<std::size_t>(k)].motor_dof();
      auto it =
          std::find_if(motor_.begin(), motor_.end(), [&](const Motor& m) { return m.dof == dof; });
      if (it == motor_.end()) {
        motor_.push_back(Motor{dof, {}});
        it = motor_.end() - 1;
      }
      it->sides.push_back(k);
    }
    const double mechanical_max =
        std::min(side_[0].max_half_opening(), side_[1].max_half_opening()) * 2.0;
    half_max_mech_m_ = 0.5 * mechanical_max;
    hold_m_[0] = hold_m_[1] = half_max_mech_m_;
    const double default_width =
        spec ? spec->datasheet.stroke_m : ggtwin::kKg2Geometry.max_opening_m;
    max_width_m_ = p.get_double("max_width_m", std::min(default_width, mechanical_max),
                                {"the widest opening, at most the fingers' mechanical limit",
                                 "the spec's stroke, or 0.07 (the KG-2 as the paper uses it)"});
    if (!(max_width_m_ > 0.0 && max_width_m_ <= mechanical_max + 1e-12))
      p.fail("max_width_m", "must be in (0, " + std::to_string(mechanical_max) + "] m");
    // Joint limits in opening terms: the slowest side's, the weakest motor's.
    double joint_rate = 0.0, joint_force = std::numeric_limits<double>::infinity();
    for (const Motor& m : motor_) {
      const auto& j = model.dof_joint(m.dof);
      double lever = 0.0;
      for (int k : m.sides)
        lever += std::abs(side_[static_cast<std::size_t>(k)].lever(0.5 * (j.lower + j.upper)));
      joint_rate += j.velocity_limit * lever;
      joint_force = std::min(joint_force, j.effort_limit / lever);
    }
    max_rate_mps_ = p.get_double(
        "max_rate_mps", std::min(spec ? spec->datasheet.max_speed_mps : 0.1, joint_rate),
        {"how fast the opening changes when the fingers move freely",
         "the spec's highest speed, or 0.1; the joints' velocity limits if lower"});
    if (!(max_rate_mps_ > 0.0)) p.fail("max_rate_mps", "must be positive");
    press_rate_mps_ =
        p.get_double("press_rate_mps", std::max(0.4, max_rate_mps_),
                     "how fast a finger touching an object may follow it in (>= max_rate_mps)");
    if (!(press_rate_mps_ >= max_rate_mps_))
      p.fail("press_rate_mps", "must be at least max_rate_mps");
    // A datasheet cannot make the joints stronger than the URDF's effort limits.
    max_force_n_ = spec ? std::min(spec->datasheet.max_force_n, joint_force) : joint_force;
    force_n_ = p.get_double(
        "force_limit_n",
        spec ? spec->grip_force_n : std::min(ggtwin::kKg2Geometry.grip_force_n, max_force_n_),
        {"each finger's force limit until a width command sets one",
         "the spec's grip_force_n, or 20 (the joints' effort limit if lower)"});
    if (!(force_n_ > 0.0 && force_n_ <= max_force_n_))
      p.fail("force_limit_n", "must be in (0, " + std::to_string(max_force_n_) + "] N");
    gain_per_s_ = p.get_double("width_gain_per_s", 20.0,
                               "proportional gain of a width command: rate = gain * error");
    if (!(gain_per_s_ > 0.0)) p.fail("width_gain_per_s", "must be positive");
    const double friction =
        p.get_double("finger_friction", spec ? spec->datasheet.pad_friction : 1.0,
                     {"lateral friction of the pads", "the spec's pad_friction, or 1.0"});
    if (!(friction >= 0.0)) p.fail("finger_friction", "must not be negative");
    const double start =
        p.get_double("start_width_m", max_width_m_, {"the opening at start", "max_width_m"});
    if (start < 0.0 || start > max_width_m_) p.fail("start_width_m", "must be in [0, max_width_m]");
    // The fingers the planners see: the spec's pads, else the URDF's (the left finger's
    // pad box), unless set.
    const ggtwin::GripperGeometry shape =
        spec ? spec->geometry()
             : ggtwin::sim::finger_shape_from_urdf(model, finger_joint[0], ggtwin::kKg2Geometry)
                   .value_or(ggtwin::kKg2Geometry);
    hand_ = ggtwin::read_finger_shape(
        p, shape, spec ? "the spec's pad" : "the left finger's collision box in the URDF");
    hand_.max_opening_m = max_width_m_;
    hand_.grip_force_n = force_n_;
    hand_.max_force_n = max_force_n_;
    hand_.max_speed_mps = max_rate_mps_;
    // Soft-finger pads: a rubber patch of radius a resists twisting about the contact
    // normal up to (2/3) mu a N; 5 mm is a ~7.5 mm patch. Without it two point contacts
    // let a held cylinder swing about the closing axis and fall out on the lift.
    const double spin = p.get_double("finger_spinning_friction_m", 0.005,
                                     "torsional friction of the pads (a rubber patch's radius)");
    if (!(spin >= 0.0)) p.fail("finger_spinning_friction_m", "must not be negative");
    non_backdrivable_ = p.get_bool("non_backdrivable", false,
                                   "true: while closing, neither finger gives back opening");
    if (non_backdrivable_ && (motor_.size() != 2U || !side_[0].linear() || !side_[1].linear()))
      p.fail("non_backdrivable", "needs two prismatic fingers, each on its own motor");
    // The pads' contact points outlive Bullet's own breaking threshold (pad_contacts.h).
    ggtwin::sim::PadContactOptions touch;
    touch.contact_distance_m = p.get_double("contact_distance_m", touch.contact_distance_m,
                                            "a finger within this of something is in contact");
    if (!(touch.contact_distance_m >= 0.0)) p.fail("contact_distance_m", "must not be negative");
    touch.breaking_m =
        p.get_double("pad_contact_breaking_m", touch.breaking_m,
                     "the pads' contact points last until the bodies drift this far apart (at "
                     "most 0.02); 0: Bullet's own threshold");
    if (!(touch.breaking_m >= 0.0 && touch.breaking_m <= 0.02))
      p.fail("pad_contact_breaking_m", "must be in [0, 0.02] m");
    try {
      pads_.emplace(*world, *robot_, std::array<int, 2>{link_[0], link_[1]}, touch);
    } catch (const ggtwin::InputError& e) {  // a pad link without a collision shape
      p.fail(spec ? "description" : "left_finger_joint", e.what());
    }
    for (int k = 0; k < 2; ++k) {
      robot_->set_link_friction(link_[k], friction);
      robot_->set_link_spinning_friction(link_[k], spin);
    }
    Eigen::VectorXd q = robot_->positions();
    for (const Motor& m : motor_)
      q[m.dof] = side_[static_cast<std::size_t>(m.sides.front())].motor_for(0.5 * start);
    robot_->set_positions(model.with_mimics(q));
    target_m_ = start;
    world_ = world;
    ggtwin::sim::RobotHand hand{left,
                                right,
                                model.links()[static_cast<std::size_t>(link_[0])].name,
                                model.links()[static_cast<std::size_t>(link_[1])].name,
                                tool_link,
                                ""};
    if (spec) hand.palm_root_link = ggtwin::sim::hand_root_link(spec->urdf);
    world_->set_robot_hand(robot_name, hand);
    participant_ = world_->add_participant("sim_gripper", [this](double dt) { step(dt); });
  }
  void cleanup() override { release(); }
  void deactivate() override {
    std::lock_guard lock(mutex_);
    velocity_mode_ = true;
    rate_mps_ = 0.0;
  }

  [[nodiscard]] ggtwin::GripperState state() const override {
    std::lock_guard lock(mutex_);
    ggtwin::GripperState s;
    if (!robot_) return s;
    s.width_m = width(robot_->positions());
    s.max_width_m = max_width_m_;
    s.in_contact = contact_[0] || contact_[1];
    s.grip_force_n = 0.5 * (force_[0] + force_[1]);
    return s;
  }
  [[nodiscard]] ggtwin::GripperGeometry geometry() const override { return hand_; }
  void command_velocity(double rate_mps) override {
    std::lock_guard lock(mutex_);
    velocity_mode_ = true;
    rate_mps_ = std::clamp(rate_mps, -max_rate_mps_, max_rate_mps_);
  }
  void command_width(double width_m, double force_limit_n) override {
    std::lock_guard lock(mutex_);
    velocity_mode_ = false;
    target_m_ = std::clamp(width_m, 0.0, max_width_m_);
    if (force_limit_n > 0.0) force_n_ = std::min(force_limit_n, max_force_n_);
  }

 private:
  // The opening: each side's half-opening at its motor's position.
  [[nodiscard]] double width(const Eigen::VectorXd& q) const {
    return side_[0].half_opening(q[side_[0].motor_dof()]) +
           side_[1].half_opening(q[side_[1].motor_dof()]);
  }
  void step(double dt_s) {
    std::lock_guard lock(mutex_);
    sense(dt_s);
    const Eigen::VectorXd q = robot_->positions();
    const double half_max = 0.5 * max_width_m_, half_rate = 0.5 * max_rate_mps_;
    for (const Motor& m : motor_) {
      // The motor's rate in half-opening terms, from its first side (the sides a motor
      // drives move symmetrically); a pressing side lets it follow faster.
      const auto& lead = side_[static_cast<std::size_t>(m.sides.front())];
      const double qk = q[m.dof], hk = lead.half_opening(qk), lever = lead.lever(qk);
      bool pressing = false;
      double force_lever = 0.0;
      for (int k : m.sides) {
        pressing = pressing || contact_[k];
        force_lever += std::abs(side_[static_cast<std::size_t>(k)].lever(qk));
      }
      // The ratchet (non_backdrivable, prismatic fingers on their own motors): while
      // closing, neither finger gives back opening it has made.
      if (non_backdrivable_) {
        const bool ratchet =
            !velocity_mode_ && 0.5 * target_m_ < std::max(q[motor_[0].dof], q[motor_[1].dof]);
        hold_m_[m.sides.front()] =
            ratchet ? std::min(hold_m_[m.sides.front()], qk) : half_max_mech_m_;
        robot_->set_upper_limit(m.dof, hold_m_[m.sides.front()]);
      }
      double v = velocity_mode_ ? 0.5 * rate_mps_ : gain_per_s_ * (0.5 * target_m_ - hk);
      // A finger pressing on an object keeps its force while it follows the object in:
      // a current-limited motor at stall pushes at its limit, where a velocity cap would
      // let go once the solver leaves the pad a fraction of a millimetre behind, as on a
      // lift that squeezes it out of a shoulder pinch.
      const double half_in = pressing ? 0.5 * press_rate_mps_ : half_rate;
      v = std::clamp(v, -half_in, half_rate);
      if (hk >= half_max && v > 0.0) v = std::min(v, (half_max - hk) / dt_s);  // soft max opening
      if (hk <= 0.0 && v < 0.0) v = 0.0;
      // To the joint: its rate and the effort that puts force_n_ on each pad it drives.
      robot_->set_motor(m.dof, v / lever, force_n_ * force_lever, dt_s);
    }
  }
  // Each pad's contacts with anything but the robot itself.
  void sense(double dt_s) {
    const auto reading = pads_->sense(dt_s);
    for (int k = 0; k < 2; ++k) {
      contact_[k] = reading[static_cast<std::size_t>(k)].contact;
      force_[k] = reading[static_cast<std::size_t>(k)].force_n;
    }
  }
  void release() {
    if (world_ == nullptr) return;
    world_->remove_participant(participant_);
    world_ = nullptr;
    pads_.reset();
    robot_.reset();
  }

  mutable std::mutex mutex_;
  PhysicsWorld* world_ = nullptr;
  std::shared_ptr<ggtwin::sim::RobotMultiBody> robot_;
  struct Motor {
    int dof;
    std::vector<int> sides;  // 0 left, 1 right
  };
  std::vector<ggtwin::sim::FingerSide> side_;  // left, right
  std::vector<Motor> motor_;
  int link_[2] = {0, 0};
  ggtwin::GripperGeometry hand_ = ggtwin::kKg2Geometry;
  double max_width_m_ = hand_.max_opening_m, max_rate_mps_ = hand_.max_speed_mps,
         press_rate_mps_ = 0.4, max_force_n_ = hand_.max_force_n, force_n_ = hand_.grip_force_n;
  double gain_per_s_ = 20.0;
  std::optional<ggtwin::sim::PadContacts> pads_;
  double target_m_ = hand_.max_opening_m, rate_mps_ = 0.0;
  bool velocity_mode_ = false;
  bool contact_[2] = {false, false};
  double force_[2] = {0.0, 0.0};
  double half_max_mech_m_ = 0.0425, hold_m_[2] = {0.0425, 0.0425};
  bool non_backdrivable_ = true;
  int participant_ = 0;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(
    SimGripper, "sim_gripper", "gripper",
    "A parallel-jaw hand (a gripper spec; default the KG-2) on the sim_arm robot "
    "in sim_world: force-limited finger motors, width, contact and grip force "
    "from Bullet contacts")
