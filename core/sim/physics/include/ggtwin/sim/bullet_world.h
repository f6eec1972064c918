// The Bullet implementation of PhysicsWorld: a btMultiBodyDynamicsWorld with a static
// table, gravity, a fixed step and solver settings tuned for grasping (see
// plugins/sim_world/NOTES.md), object loading from manifests and box-drop placement
// (box_drop.h).
// The "sim_world" plugin is this class; tests and `ggtwin bench sim` use it directly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/sim/object_shape.h"
#include "ggtwin/sim/physics_world.h"

class btMultiBodyConstraintSolver;

namespace ggtwin::sim {

struct BulletWorldConfig {
  double step_s = 1.0 / 240.0;  // fixed physics step
  // The arm is a seven-link chain solved by projected Gauss-Seidel: at 50 iterations a
  // grip was not converged, and a 25 mm die squeezed at 20 N slid out on the lift (3 of
  // 8 scripted grasps held; 8 of 8 at 200).
  int solver_iterations = 200;
  // The solver stops early once no constraint row changes velocity by more than this
  // (m/s or rad/s); 0 always runs solver_iterations.
  double solver_tolerance = 1e-4;
  double gravity_mps2 = 9.81;  // along -z
  double table_top_z_m = 0.0;
  Eigen::Vector3d table_size_m{1.0, 1.0, 0.05};
  Eigen::Vector2d table_center_xy_m{0.45, 0.0};
  double table_friction = 0.7;
  Workspace workspace;
  double rest_hold_s = 0.5;  // at rest this long on end counts as settled
};

class BulletWorld : public PhysicsWorld {
 public:
  BulletWorld();
  explicit BulletWorld(const BulletWorldConfig& config);
  ~BulletWorld() override;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // Parameters: step_s, solver_iterations, solver_tolerance, gravity_mps2, table_top_z_m,
  // table_size_m, table_friction, workspace_center_xy_m, workspace_size_xy_m, objects_dir,
  // object_sets (list of set names: <objects_dir>/<set>.yaml), manifests (list of extra manifest
  // files), objects (names to keep; default all), placement (drop | none), drop_seed
  // (default: the scenario seed). Rebuilds the world and drops the objects.
  void configure(const PluginContext& context) override;
  void cleanup() override;
  // Rebuilds an empty world (table only) with `config`; participants stay. Refused
  // (InputError) while a robot (btMultiBody) is in the world: it would dangle.
  void reset(const BulletWorldConfig& config);
  [[nodiscard]] const BulletWorldConfig& config() const { return config_; }

  // World
  [[nodiscard]] const Clock& clock() const override { return clock_; }
  [[nodiscard]] double step_s() const override { return config_.step_s; }
  void step() override;
  int add_participant(std::string name, StepCallback callback) override;
  void remove_participant(int id) override;

  // PhysicsWorld
  [[nodiscard]] btMultiBodyDynamicsWorld& dynamics() override { return *world_; }
  [[nodiscard]] double table_top_z_m() const override { return config_.table_top_z_m; }
  [[nodiscard]] const Workspace& workspace() const override { return config_.workspace; }
  [[nodiscard]] const btCollisionObject* table_body() const override;
  [[nodiscard]] std::vector<SimObject> objects() const override;
  [[nodiscard]] int object_id_of(const btCollisionObject* body) const override;
  int add_object(const ObjectSpec& spec, const Eigen::Isometry3d& T_base_object) override;
  void remove_object(int id) override;
  void remove_all_objects() override;
  void perturb_object(int id, const Eigen::Vector3d& translation_m,
                      const Eigen::AngleAxisd& rotation) override;
  void scale_object_friction(int id, double factor) override;
  [[nodiscard]] Eigen::Vector2d object_z_range_m(int id) const override;
  bool settle(double max_s) override;
  void add_fence(double height_m) override;
  void remove_fence() override;
  [[nodiscard]] std::uint64_t state_hash() const override;

  // The objects a plugin's parameters select (object_sets, manifests, objects).
  static std::vector<ObjectSpec> select_objects(const Params& params);

 private:
  struct Body;
  struct Participant {
    int id;
    std::string name;
    StepCallback callback;
  };
  struct Bullet;  // the Bullet machinery, torn down in reverse order
  [[nodiscard]] const Body& body(int id) const;
  [[nodiscard]] bool at_rest() const;
  // Lowest and highest z of the body's collision shapes (m, with their margins).
  [[nodiscard]] Eigen::Vector2d world_z_range_m(const Body& b) const;

  BulletWorldConfig config_;
  SimClock clock_;
  std::unique_ptr<Bullet> bullet_;
  btMultiBodyDynamicsWorld* world_ = nullptr;
  std::map<int, std::unique_ptr<Body>> bodies_;  // by id: ordered, deterministic
  std::vector<Participant> participants_;        // stepped in registration order
  int next_object_id_ = 1;
  int next_participant_id_ = 1;
};

}  // namespace ggtwin::sim
