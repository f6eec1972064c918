// Arm "sim_arm": the Kinova Mico of robots/mico_kg2.urdf as a Bullet multibody in the
// sim_world. It spawns the robot (registered with the world under `robot_name`, so
// sim_gripper drives the same instance's fingers), places the tool at a start pose by
// IK, and on every world step turns the commanded Cartesian twist into joint velocity
// motor targets (ggtwin::sim::ArmVelocityController: damped least squares, velocity
// and position limits, gravity feed-forward). Poses come from the model's kinematics
// at Bullet's joint positions; the base frame is the world frame.
//
// The Mico's top-down reach is short (tool pointing down: about 0.15-0.45 m from the
// robot base at table height, no higher than ~0.35 m), so the robot base defaults to
// (0.15, 0, 0): the world's default workspace centre (0.45, 0) is then 0.30 m in front
// of it, where the arm is well conditioned. Start pose default: (0.45, 0, 0.30).
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/arm.h"
#include "ggtwin/error.h"
#include "ggtwin/gripper_spec.h"
#include "ggtwin/sim/contact_scan.h"
#include "ggtwin/sim/hand_mount.h"
#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/robot_arm_control.h"

namespace {

using ggtwin::sim::PhysicsWorld;

// A file under robots/, from the source tree when run from the build, else installed.
std::filesystem::path robots_file(const std::filesystem::path& name) {
  const std::filesystem::path source = std::filesystem::path(GGTWIN_SOURCE_ROBOTS_DIR) / name;
  if (std::filesystem::exists(source)) return source;
  return std::filesystem::path(GGTWIN_INSTALL_ROBOTS_DIR) / name;
}

// Tool frame looking straight down (z along -z of the world), closing direction x at
// `yaw` about the vertical.
Eigen::Isometry3d top_down(const Eigen::Vector3d& xyz, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = xyz;
  return T;
}

class SimArm final : public ggtwin::Arm {
 public:
  ~SimArm() override { release(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    auto* world = dynamic_cast<PhysicsWorld*>(ctx.world);
    if (world == nullptr) {
      throw ggtwin::ConfigError(
          p.mark().str() + ": sim_arm (role '" + ctx.role + "') needs a physics world such as " +
          (ctx.world == nullptr ? "sim_world, and the scenario has no world role"
                                : "sim_world; the world role's plugin is not one"));
    }
    const std::filesystem::path urdf =
        p.get_path("urdf", robots_file("mico.urdf"),
                   {"the arm's URDF", "robots/mico.urdf (the Mico and its wrist camera)"});
    // The hand: the gripper role's spec, mounted on the flange. mount_hand false takes
    // the URDF as it is (an arm description that carries its own hand).
    const bool mount_hand =
        p.get_bool("mount_hand", true, "mount the gripper spec's hand on flange_link");
    const std::filesystem::path hand = p.get_path(
        "hand",
        ctx.hand_description.empty() ? robots_file("kg2/gripper.yaml") : ctx.hand_description,
        {"the gripper spec whose hand is mounted",
         "the gripper role's description, or robots/kg2/gripper.yaml"});
    const std::string flange_link =
        p.get_string("flange_link", "mico_flange", "the arm's link the hand bolts to");
    std::optional<ggtwin::GripperSpec> spec;
    if (mount_hand) {
      try {
        spec = ggtwin::load_gripper_spec(hand);
      } catch (const ggtwin::InputError& e) {
        p.fail("hand", e.what());
      }
    }
    robot_name_ = p.get_string("robot_name", "mico",
                               "the name sim_gripper and the protocols find the robot by");
    ggtwin::sim::RobotSpawnOptions spawn;
    const Eigen::Vector3d base_xyz = p.get_vector("base_xyz_m", Eigen::Vector3d(0.15, 0.0, 0.0),
                                                  "where the robot base stands, world frame");
    const double base_yaw = p.get_double("base_yaw_rad", 0.0, "the robot base's turn about z");
    spawn.T_world_base.linear() =
        Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    spawn.T_world_base.translation() = base_xyz;
    spawn.friction =
        p.get_double("link_friction", spawn.friction, "lateral friction of every link");
    const Eigen::Vector3d start_xyz =
        p.get_vector("start_xyz_m", Eigen::Vector3d(0.45, 0.0, 0.30),
                     "the tool's start position, pointing down, reached by IK");
    const double start_yaw =
        p.get_double("start_yaw_rad", 0.0, "the tool's start turn about the vertical");
    ggtwin::sim::ArmControlLimits limits;
    limits.max_linear_mps = p.get_double("max_linear_mps", limits.max_linear_mps,
                                         "the commanded tool speed is clipped to this");
    limits.max_angular_radps = p.get_double("max_angular_radps", limits.max_angular_radps,
                                            "the commanded tool rotation rate is clipped to this");
    limits.damping =
        p.get_double("damping", limits.damping,
                     "damped least squares: the damping near singularities (m or rad)");
    limits.pose_gain_per_s =
        p.get_double("pose_gain_per_s", limits.pose_gain_per_s,
                     "pull towards the integrated reference pose, against sag and drift; 0: off");
    limits.max_reference_lead_m =
        p.get_double("max_reference_lead_m", limits.max_reference_lead_m,
                     "how far the reference may run ahead of the tool; 0: unbounded");
    limits.max_reference_lead_rad =
        p.get_double("max_reference_lead_rad", limits.max_reference_lead_rad,
                     "how far the reference may turn ahead of the tool; 0: unbounded");
    limits.gravity_compensation =
        p.get_bool("gravity_compensation", true, "feed-forward gravity torques on every joint");
    if (!(limits.max_linear_mps > 0.0)) p.fail("max_linear_mps", "must be positive");
    if (!(limits.max_angular_radps > 0.0)) p.fail("max_angular_radps", "must be positive");
    if (!(limits.damping >= 0.0)) p.fail("damping", "must not be negative");
    if (!(limits.pose_gain_per_s >= 0.0)) p.fail("pose_gain_per_s", "must not be negative");
    if (!(limits.max_reference_lead_m >= 0.0))
      p.fail("max_reference_lead_m", "must not be negative (0: unbounded)");
    if (!(limits.max_reference_lead_rad >= 0.0))
      p.fail("max_reference_lead_rad", "must not be negative (0: unbounded)");
    const std::string tool_link =
        p.get_string("tool_link", spec ? spec->tool_link : "tool_frame",
                     {"the URDF link of the tool frame T", "the hand's, or tool_frame"});
    const std::string camera_link = p.get_string("camera_link", "camera_optical_frame",
                                                 "the URDF link of the camera's optical frame");

    ggtwin::sim::RobotModel model = [&] {
      try {
        if (!spec) return ggtwin::sim::RobotModel::from_urdf_file(urdf);
        return ggtwin::sim::RobotModel::from_urdf_string(
            ggtwin::sim::mount_hand_urdf(urdf, spec->urdf, flange_link),
            urdf.string() + " + " + spec->urdf.string(), urdf.parent_path());
      } catch (const ggtwin::InputError& e) {
        p.fail(spec ? "hand" : "urdf", e.what());
      }
    }();
    try {
      tool_ = model.link_index(tool_link);
    } catch (const ggtwin::InputError& e) {
      p.fail("tool_link", e.what());
    }
    // The wrist senses every contact of the hand it carries: from the mounted hand's
    // root down (a linkage's fingers hang from its body, not from the tool link), else
    // from the tool link.
    sensor_root_ = tool_;
    if (spec) sensor_root_ = model.link_index(ggtwin::sim::hand_root_link(spec->urdf));
    try {
      camera_ = model.link_index(camera_link);
    } catch (const ggtwin::InputError& e) {
      p.fail("camera_link", e.what());
    }
    // The start pose, by IK from several seeds.
    const Eigen::Isometry3d T_base_start =
        spawn.T_world_base.inverse() * top_down(start_xyz, start_yaw);
    double err = 0;
    const Eigen::VectorXd q = ggtwin::sim::solve_ik_multistart(model, tool_, T_base_start, &err);
    if (err > 1e-4) {
      p.fail("start_xyz_m", "start tool pose out of reach of '" + model.name() + "' (IK error " +
                                std::to_string(err * 1000.0) + " mm)");
    }
    try {
      robot_ = world->spawn_robot(robot_name_, std::move(model), spawn);
    } catch (const ggtwin::InputError& e) {
      p.fail("robot_name", e.what());
    }
    world_ = world;
    robot_->set_positions(q);
    controller_ = std::make_unique<ggtwin::sim::ArmVelocityController>(*robot_, tool_, limits);
    collect_hand_colliders();
    participant_ = world_->add_participant("sim_arm", [this](double dt) {
      std::lock_guard lock(mutex_);
      sense_tool_force(dt);
      controller_->step(dt);
    });
  }
  void deactivate() override { stop(); }
  void cleanup() override { release(); }

  [[nodiscard]] Eigen::Isometry3d T_base_tool() const override {
    std::lock_guard lock(mutex_);
    return robot_->T_world_link(tool_);
  }
  [[nodiscard]] Eigen::Isometry3d T_base_camera() const override {
    std::lock_guard lock(mutex_);
    return robot_->T_world_link(camera_);
  }
  void command_twist(const ggtwin::Twist& v_base_tool) override {
    std::lock_guard lock(mutex_);
    controller_->command(v_base_tool);
  }
  void stop() override {
    std::lock_guard lock(mutex_);
    if (controller_) controller_->stop();
  }
  // From the contacts of the previous physics step, as the real arm estimates it.
  [[nodiscard]] std::optional<Eigen::Vector3d> tool_force_n() const override {
    std::lock_guard lock(mutex_);
    return tool_force_n_;
  }

 private:
  // The colliders of the sensor's root link and every link beyond it (the hand's body,
  // fingers and tool link; the camera where it hangs from them).
  void collect_hand_colliders() {
    const auto& links = robot_->model().links();
    const auto& joints = robot_->model().joints();
    std::vector<bool> distal(links.size(), false);
    distal[static_cast<std::size_t>(sensor_root_)] = true;
    for (std::size_t l = 0; l < links.size(); ++l) {  // parents come first
      const int j = links[l].parent_joint;
      if (j >= 0 &&
          distal[static_cast<std::size_t>(joints[static_cast<std::size_t>(j)].parent_link)])
        distal[l] = true;
    }
    hand_.clear();
    for (std::size_t l = 0; l < links.size(); ++l) {
      const btCollisionObject* c = distal[l] ? robot_->collider(static_cast<int>(l)) : nullptr;
      if (c != nullptr && std::find(hand_.begin(), hand_.end(), c) == hand_.end())
        hand_.push_back(c);
    }
  }
  void sense_tool_force(double dt_s) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    ggtwin::sim::for_each_outside_contact(
        *world_->dynamics().getDispatcher(), hand_, &robot_->multibody(),
        [&](const ggtwin::sim::OutsideContact& c) {
          const btManifoldPoint& pt = *c.point;
          // Impulses act on body A along the normal (B to A) and friction directions.
          const btVector3 j = pt.m_normalWorldOnB * pt.getAppliedImpulse() +
                              pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                              pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
          const Eigen::Vector3d on_a(j.x(), j.y(), j.z());
          f += (c.ours_is_body0 ? on_a : -on_a) / dt_s;
        });
    tool_force_n_ = f;
  }

  void release() {
    if (world_ == nullptr) return;
    world_->remove_participant(participant_);
    controller_.reset();
    robot_.reset();
    world_->remove_robot(robot_name_);
    world_ = nullptr;
  }

  mutable std::mutex mutex_;
  PhysicsWorld* world_ = nullptr;
  std::string robot_name_;
  std::shared_ptr<ggtwin::sim::RobotMultiBody> robot_;
  std::unique_ptr<ggtwin::sim::ArmVelocityController> controller_;
  int tool_ = 0, camera_ = 0;
  int participant_ = 0;
  std::vector<const btCollisionObject*> hand_;
  Eigen::Vector3d tool_force_n_ = Eigen::Vector3d::Zero();
  int sensor_root_ = 0;  // the link whose subtree the tool force is sensed on
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(SimArm, "sim_arm", "arm",
                       "Kinova Mico (URDF) in the Bullet sim_world: Cartesian velocity control by "
                       "damped least squares, gravity feed-forward, wrist camera pose")
