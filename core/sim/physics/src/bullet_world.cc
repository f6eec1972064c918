#include "ggtwin/sim/bullet_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "ggtwin/error.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::sim {
namespace {

btScalar s(double v) { return static_cast<btScalar>(v); }

// A body slower than both is at rest (settle(), and Bullet's sleeping).
constexpr double kRestLinear_mps = 0.005;
constexpr double kRestAngular_radps = 0.05;

// FNV-1a over raw bytes.
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  void scalar(btScalar v) { bytes(&v, sizeof v); }
  void vec(const btVector3& v) {
    for (int i = 0; i < 3; ++i) scalar(v[i]);  // not the 4th (padding) float
  }
  void transform(const btTransform& T) {
    for (int r = 0; r < 3; ++r) vec(T.getBasis()[r]);
    vec(T.getOrigin());
  }
};

}  // namespace

struct BulletWorld::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btBoxShape table_shape{btVector3(0.5f, 0.5f, 0.025f)};
  std::unique_ptr<btRigidBody> table;
  std::vector<std::unique_ptr<btBoxShape>> fence_shapes;
  std::vector<std::unique_ptr<btRigidBody>> fence;
};

struct BulletWorld::Body {
  int id = -1;
  std::string name;
  double no_return_fraction = 0.0;
  bool parts_differ_in_return = false;  // the parts' fractions are not all the same
  std::unique_ptr<ObjectShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> rigid;
};

BulletWorld::BulletWorld() : BulletWorld(BulletWorldConfig{}) {}
BulletWorld::BulletWorld(const BulletWorldConfig& config) { reset(config); }

BulletWorld::~BulletWorld() {
  remove_all_robots();
  remove_all_objects();
  remove_fence();
  if (bullet_ && bullet_->table) bullet_->world.removeRigidBody(bullet_->table.get());
}

void BulletWorld::reset(const BulletWorldConfig& config) {
  if (!(config.step_s > 0.0 && config.step_s <= 0.01))
    throw InputError("step_s must be in (0, 0.01] s for stable grasps");
  if (config.solver_iterations < 1 || config.solver_iterations > 1000)
    throw InputError("solver_iterations must be in [1, 1000]");
  // A robot (RobotMultiBody) holds references into the dynamics world: rebuilding it
  // under a spawned robot would leave the robot dangling.
  if (world_ != nullptr && world_->getNumMultibodies() > 0) {
    throw InputError("cannot reset the world while " + std::to_string(world_->getNumMultibodies()) +
                     " robot(s) are spawned in it; remove them first");
  }
  remove_all_objects();
  remove_fence();
  if (bullet_ && bullet_->table) bullet_->world.removeRigidBody(bullet_->table.get());
  bullet_.reset();
  config_ = config;
  bullet_ = std::make_unique<Bullet>();
  world_ = &bullet_->world;
  world_->setGravity(btVector3(0, 0, s(-config.gravity_mps2)));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = config.solver_iterations;
  // Bullet compares the largest squared velocity correction of an iteration.
  info.m_leastSquaresResidualThreshold = s(config.solver_tolerance * config.solver_tolerance);
  // Split impulse only for deep penetrations (Bullet's default threshold, -4 cm): the
  // shallow squeeze of a closed gripper must stay a normal force, so friction can hold.
  info.m_splitImpulse = 1;
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;  // deterministic order
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  // Table: a static box whose top face is z = table_top_z_m.
  const Eigen::Vector3d half = 0.5 * config.table_size_m;
  bullet_->table_shape = btBoxShape(btVector3(s(half.x()), s(half.y()), s(half.z())));
  bullet_->table_shape.setMargin(0.001f);
  btTransform T_table(btQuaternion::getIdentity(),
                      btVector3(s(config.table_center_xy_m.x()), s(config.table_center_xy_m.y()),
                                s(config.table_top_z_m - half.z())));
  btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, &bullet_->table_shape);
  ci.m_startWorldTransform = T_table;
  ci.m_friction = s(config.table_friction);
  // No rolling friction on the table: Bullet 3 combines a pair's rolling friction as
  // rf_a * f_b + rf_b * f_a (not rf_a * rf_b), so a table value would add
  // rf_table * f_object (~0.7 m of lever) to every object and hold a die on a corner.
  ci.m_rollingFriction = 0.0f;
  bullet_->table = std::make_unique<btRigidBody>(ci);
  world_->addRigidBody(bullet_->table.get());
  clock_.reset();
}

void BulletWorld::configure(const PluginContext& ctx) {
  const Params& p = ctx.params;
  BulletWorldConfig c;
  c.step_s = p.get_double("step_s", c.step_s, "fixed physics step, at most 0.01 s");
  if (!(c.step_s > 0.0 && c.step_s <= 0.01)) p.fail("step_s", "step_s must be in (0, 0.01] s");
  c.solver_iterations = static_cast<int>(p.get_int(
      "solver_iterations", c.solver_iterations, "constraint solver iterations per step (1-1000)"));
  if (c.solver_iterations < 1 || c.solver_iterations > 1000)
    p.fail("solver_iterations", "solver_iterations must be in [1, 1000]");
  c.solver_tolerance = p.get_double(
      "solver_tolerance", c.solver_tolerance,
      "the solver stops early once no row changes velocity by more than this (m/s or rad/s); "
      "0 always runs every iteration");
  if (!(c.solver_tolerance >= 0.0 && c.solver_tolerance <= 1.0))
    p.fail("solver_tolerance", "solver_tolerance must be in [0, 1] m/s");
  c.gravity_mps2 =
      p.get_double("gravity_mps2", c.gravity_mps2, "gravitational acceleration, along -z");
  c.table_top_z_m = p.get_double("table_top_z_m", c.table_top_z_m, "height of the table top");
  c.table_size_m =
      p.get_vector("table_size_m", c.table_size_m, "the table box's size: x, y and thickness");
  if (!(c.table_size_m.minCoeff() > 0.0)) p.fail("table_size_m", "table sizes must be positive");
  c.table_friction =
      p.get_double("table_friction", c.table_friction, "Coulomb friction of the table top");
  c.workspace.center_xy_m = p.get_vector("workspace_center_xy_m", c.workspace.center_xy_m,
                                         "centre of the area objects are dropped into");
  c.table_center_xy_m = p.get_vector("table_center_xy_m", c.workspace.center_xy_m,
                                     {"centre of the table top", "workspace_center_xy_m"});
  c.workspace.size_xy_m = p.get_vector("workspace_size_xy_m", c.workspace.size_xy_m,
                                       "size of the area objects are dropped into (x, y)");
  if (!(c.workspace.size_xy_m.minCoeff() > 0.0))
    p.fail("workspace_size_xy_m", "workspace sizes must be positive");
  const std::string placement = p.get_string(
      "placement", "drop",
      "drop: the objects are shaken in a box and emptied onto the table at configure; none: "
      "not placed (a grasp protocol drops each attempt's own)");
  if (placement != "drop" && placement != "none")
    p.fail("placement", "placement must be 'drop' or 'none', found '" + placement + "'");
  const auto seed = static_cast<std::uint64_t>(
      p.get_int("drop_seed", static_cast<std::int64_t>(ctx.seed),
                {"seed of the drop's orientations and spots", "the run's seed"}));
  std::vector<ObjectSpec> specs = select_objects(p);
  reset(c);
  if (placement == "drop" && !specs.empty()) drop_objects(*this, specs, seed);
}

std::vector<ObjectSpec> BulletWorld::select_objects(const Params& p) {
  std::vector<ObjectManifest> manifests;
  const std::filesystem::path dir =
      p.get_path("objects_dir", default_objects_dir(),
                 {"folder of the object-set manifests <set>.yaml",
                  "$GGTWIN_OBJECTS_DIR, else the repository's objects/"});
  for (const auto& [set, node] :
       p.get_names("object_sets", "object sets to load, each <objects_dir>/<set>.yaml")) {
    const auto file = dir / (set + ".yaml");
    if (!std::filesystem::exists(file))
      node->fail("no object set '" + set + "' (" + file.string() + ")");
    manifests.push_back(load_object_manifest(file));
  }
  for (const auto& [path, node] :
       p.get_names("manifests", "further object manifest files (relative to the scenario)")) {
    std::filesystem::path file;
    try {
      file = expand_env(path);
    } catch (const InputError& e) {
      node->fail(e.what());
    }
    if (file.is_relative() && !p.base_dir().empty()) file = p.base_dir() / file;
    if (!std::filesystem::exists(file)) node->fail("object manifest not found: " + file.string());
    manifests.push_back(load_object_manifest(file));
  }
  const auto wanted =
      p.get_names("objects", {"names of the objects to keep from the sets and manifests", "all"});
  std::vector<ObjectSpec> out;
  if (wanted.empty()) {
    for (const auto& m : manifests) out.insert(out.end(), m.objects.begin(), m.objects.end());
    return out;
  }
  for (const auto& [name, node] : wanted) {
    const ObjectSpec* found = nullptr;
    for (const auto& m : manifests)
      for (const auto& o : m.objects)
        if (found == nullptr && o.name == name) found = &o;
    if (found == nullptr) node->fail("no object '" + name + "' in the object sets given");
    out.push_back(*found);
  }
  return out;
}

void BulletWorld::cleanup() {
  remove_all_objects();
  participants_.clear();
}

void BulletWorld::step() {
  for (auto& p : participants_) p.callback(config_.step_s);
  world_->stepSimulation(s(config_.step_s), 0, s(config_.step_s));
  clock_.advance(config_.step_s);
}

int BulletWorld::add_participant(std::string name, StepCallback callback) {
  participants_.push_back({next_participant_id_, std::move(name), std::move(callback)});
  return next_participant_id_++;
}

void BulletWorld::remove_participant(int id) {
  std::erase_if(participants_, [id](const Participant& p) { return p.id == id; });
}

const btCollisionObject* BulletWorld::table_body() const { return bullet_->table.get(); }

const BulletWorld::Body& BulletWorld::body(int id) const {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) throw InputError("no object with id " + std::to_string(id));
  return *it->second;
}

std::vector<SimObject> BulletWorld::objects() const {
  std::vector<SimObject> out;
  for (const auto& [id, b] : bodies_) {
    SimObject o;
    o.id = id;
    o.name = b->name;
    o.no_return_fraction = b->no_return_fraction;
    if (b->parts_differ_in_return) o.part_no_return_fraction = b->shape->child_no_return_fraction;
    o.body = b->rigid.get();
    o.bounding_radius_m = b->shape->bounding_radius_m;
    o.T_base_object = to_eigen(b->rigid->getWorldTransform() * b->shape->T_object_com.inverse());
    out.push_back(o);
  }
  return out;
}

int BulletWorld::object_id_of(const btCollisionObject* body) const {
  for (const auto& [id, b] : bodies_)
    if (b->rigid.get() == body) return id;
  return -1;
}

int BulletWorld::add_object(const ObjectSpec& spec, const Eigen::Isometry3d& T_base_object) {
  auto b = std::make_unique<Body>();
  b->id = next_object_id_;
  b->name = spec.name;
  b->shape = build_object_shape(spec);
  // The body's own fraction is its parts' where they agree, else the object's (and the
  // parts carry theirs).
  const std::vector<double>& parts = b->shape->child_no_return_fraction;
  b->parts_differ_in_return =
      std::adjacent_find(parts.begin(), parts.end(), std::not_equal_to<>()) != parts.end();
  b->no_return_fraction =
      !b->parts_differ_in_return && !parts.empty() ? parts.front() : spec.no_return_fraction;
  const btTransform T_com = to_bt(T_base_object) * b->shape->T_object_com;
  b->motion = std::make_unique<btDefaultMotionState>(T_com);
  btRigidBody::btRigidBodyConstructionInfo ci(s(spec.mass_kg), b->motion.get(),
                                              b->shape->compound.get(), b->shape->inertia_kgm2);
  ci.m_friction = s(spec.friction);
  // Against the table (rolling and spinning friction 0) Bullet's combination gives
  // rf * table friction: divide by it so the object's own values are the effective ones.
  const double table_f = config_.table_friction;
  const auto against_table = [&](double f) { return s(table_f > 0.0 ? f / table_f : f); };
  ci.m_rollingFriction = against_table(spec.rolling_friction);
  ci.m_spinningFriction = against_table(spec.spinning_friction);
  ci.m_restitution = s(spec.restitution);
  // Bullet's default puts a body to sleep after 2 s under 0.8 m/s and 1 rad/s: a clamp
  // balanced on its end, or a vase still rolling, froze there and went on (toppled,
  // rolled) only once the arm's links came near and woke it, in the middle of a static
  // attempt. Asleep now means at rest by at_rest()'s measure for those 2 s.
  ci.m_linearSleepingThreshold = s(kRestLinear_mps);
  ci.m_angularSleepingThreshold = s(kRestAngular_radps);
  b->rigid = std::make_unique<btRigidBody>(ci);
  // Small objects: continuous collision against tunnelling through the table or fingers.
  b->rigid->setCcdMotionThreshold(s(0.5 * b->shape->bounding_radius_m));
  b->rigid->setCcdSweptSphereRadius(s(0.2 * b->shape->bounding_radius_m));
  world_->addRigidBody(b->rigid.get());
  bodies_[b->id] = std::move(b);
  return next_object_id_++;
}

void BulletWorld::remove_object(int id) {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) throw InputError("no object with id " + std::to_string(id));
  world_->removeRigidBody(it->second->rigid.get());
  bodies_.erase(it);
}

void BulletWorld::remove_all_objects() {
  while (!bodies_.empty()) remove_object(bodies_.begin()->first);
}

void BulletWorld::perturb_object(int id, const Eigen::Vector3d& translation_m,
                                 const Eigen::AngleAxisd& rotation) {
  const Body& b = body(id);
  const Eigen::Isometry3d T =
      to_eigen(b.rigid->getWorldTransform() * b.shape->T_object_com.inverse());
  Eigen::Isometry3d T_new = Eigen::Isometry3d::Identity();
  T_new.linear() = rotation.toRotationMatrix() * T.linear();
  T_new.translation() = T.translation() + translation_m;
  const btTransform T_com = to_bt(T_new) * b.shape->T_object_com;
  b.rigid->setWorldTransform(T_com);
  b.rigid->setInterpolationWorldTransform(T_com);
  b.motion->setWorldTransform(T_com);
  b.rigid->setLinearVelocity(btVector3(0, 0, 0));
  b.rigid->setAngularVelocity(btVector3(0, 0, 0));
  b.rigid->activate(true);
  // Forget cached contacts of the old pose.
  world_->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      b.rigid->getBroadphaseHandle(), world_->getDispatcher());
}

void BulletWorld::scale_object_friction(int id, double factor) {
  const Body& b = body(id);
  const auto k = s(factor);
  b.rigid->setFriction(b.rigid->getFriction() * k);
  b.rigid->setRollingFriction(b.rigid->getRollingFriction() * k);
  b.rigid->setSpinningFriction(b.rigid->getSpinningFriction() * k);
  b.rigid->activate(true);
}

void BulletWorld::add_fence(double height_m) {
  const Workspace& w = config_.workspace;
  const double t = 0.02, h = height_m;
  const double z = config_.table_top_z_m + 0.5 * h;
  const Eigen::Vector2d half = 0.5 * w.size_xy_m;
  struct Wall {
    double x, y, hx, hy;
  };
  const Wall walls[4] = {{half.x() + 0.5 * t, 0, 0.5 * t, half.y() + t},
                         {-half.x() - 0.5 * t, 0, 0.5 * t, half.y() + t},
                         {0, half.y() + 0.5 * t, half.x() + t, 0.5 * t},
                         {0, -half.y() - 0.5 * t, half.x() + t, 0.5 * t}};
  for (const Wall& wall : walls) {
    auto shape = std::make_unique<btBoxShape>(btVector3(s(wall.hx), s(wall.hy), s(0.5 * h)));
    shape->setMargin(0.001f);
    btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, shape.get());
    ci.m_startWorldTransform.setIdentity();
    ci.m_startWorldTransform.setOrigin(
        btVector3(s(w.center_xy_m.x() + wall.x), s(w.center_xy_m.y() + wall.y), s(z)));
    ci.m_friction = 0.3f;
    auto rb = std::make_unique<btRigidBody>(ci);
    world_->addRigidBody(rb.get());
    bullet_->fence.push_back(std::move(rb));
    bullet_->fence_shapes.push_back(std::move(shape));
  }
}

void BulletWorld::remove_fence() {
  if (!bullet_) return;
  for (auto& rb : bullet_->fence) world_->removeRigidBody(rb.get());
  bullet_->fence.clear();
  bullet_->fence_shapes.clear();
}

Eigen::Vector2d BulletWorld::object_z_range_m(int id) const { return world_z_range_m(body(id)); }

Eigen::Vector2d BulletWorld::world_z_range_m(const Body& b) const {
  // Child by child, from each convex part's support points: the compound's own box is
  // of its local bounds turned, and so is each hull's. Of a mug lying on its handle and
  // lifted 9.5 cm, the first read 1 cm, the second 3 cm.
  const btCompoundShape& compound = *b.shape->compound;
  const btTransform& T = b.rigid->getWorldTransform();
  double lo_z = std::numeric_limits<double>::infinity(), hi_z = -lo_z;
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    const btTransform T_child = T * compound.getChildTransform(i);
    const btCollisionShape* shape = compound.getChildShape(i);
    if (shape->isConvex()) {
      const auto* convex = static_cast<const btConvexShape*>(shape);
      const btVector3 down_local = T_child.getBasis().transpose() * btVector3(0, 0, -1);
      lo_z = std::min(
          lo_z, static_cast<double>((T_child * convex->localGetSupportingVertex(down_local)).z()));
      hi_z = std::max(
          hi_z, static_cast<double>((T_child * convex->localGetSupportingVertex(-down_local)).z()));
    } else {
      btVector3 lo, hi;
      shape->getAabb(T_child, lo, hi);
      lo_z = std::min(lo_z, static_cast<double>(lo.z()));
      hi_z = std::max(hi_z, static_cast<double>(hi.z()));
    }
  }
  return {lo_z, hi_z};
}

bool BulletWorld::at_rest() const {
  for (const auto& [id, b] : bodies_) {
    const btRigidBody& rb = *b->rigid;
    if (rb.getActivationState() == ISLAND_SLEEPING) continue;
    if (rb.getLinearVelocity().length() > s(kRestLinear_mps) ||
        rb.getAngularVelocity().length() > s(kRestAngular_radps))
      return false;
  }
  return true;
}

bool BulletWorld::settle(double max_s) {
  // At rest for rest_hold_s on end, not at one instant: a body tipping off a balance
  // starts below the thresholds and only then speeds up.
  const int max_steps = static_cast<int>(std::ceil(max_s / config_.step_s));
  const int hold_steps =
      std::max(1, static_cast<int>(std::ceil(config_.rest_hold_s / config_.step_s)));
  int still = 0;
  for (int i = 0; i < max_steps; ++i) {
    step();
    still = at_rest() ? still + 1 : 0;
    if (still >= hold_steps) return true;
  }
  return at_rest();
}

std::uint64_t BulletWorld::state_hash() const {
  Hasher h;
  const double t = clock_.now_s();
  h.bytes(&t, sizeof t);
  const btCollisionObjectArray& objs = world_->getCollisionObjectArray();
  for (int i = 0; i < objs.size(); ++i) {
    const btCollisionObject* o = objs[i];
    h.transform(o->getWorldTransform());
    if (const btRigidBody* rb = btRigidBody::upcast(o)) {
      h.vec(rb->getLinearVelocity());
      h.vec(rb->getAngularVelocity());
    }
  }
  for (int i = 0; i < world_->getNumMultibodies(); ++i) {
    const btMultiBody* mb = world_->getMultiBody(i);
    h.vec(mb->getBasePos());
    h.vec(mb->getBaseVel());
    h.vec(mb->getBaseOmega());
    const btQuaternion& q = mb->getWorldToBaseRot();
    for (int k = 0; k < 4; ++k) h.scalar(q[k]);
    for (int l = 0; l < mb->getNumLinks(); ++l) {
      const btMultibodyLink& link = mb->getLink(l);
      const btScalar* qpos = mb->getJointPosMultiDof(l);
      const btScalar* qvel = mb->getJointVelMultiDof(l);
      for (int k = 0; k < link.m_posVarCount; ++k) h.scalar(qpos[k]);
      for (int k = 0; k < link.m_dofCount; ++k) h.scalar(qvel[k]);
    }
  }
  return h.h;
}

}  // namespace ggtwin::sim
