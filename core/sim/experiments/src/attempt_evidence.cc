#include "attempt_evidence.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ggtwin/atomic_file.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/contact_scan.h"
#include "ggtwin/sim/evidence_meshes.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// Evidence is for reading, not for bit comparisons: micro-units keep files small.
double q(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 : 0.0; }

// A contact point this close counts as touching (the lift test's threshold).
constexpr double kTouchDistance_m = 0.002;

// The first object or table a vertical ray at (x, y) meets, skipping the robot and
// anything else that is neither: its object id, -2 for the table, -1 for nothing.
int first_hit(const PhysicsWorld& world, double x, double y) {
  const double z0 = world.table_top_z_m() + 0.5, z1 = world.table_top_z_m() - 0.01;
  const btVector3 from(static_cast<btScalar>(x), static_cast<btScalar>(y),
                       static_cast<btScalar>(z0));
  const btVector3 to(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z1));
  btCollisionWorld::AllHitsRayResultCallback hits(from, to);
  auto& dynamics = const_cast<PhysicsWorld&>(world).dynamics();  // rayTest is a query
  dynamics.rayTest(from, to, hits);
  int best = -1;
  btScalar best_fraction = 2;
  for (int i = 0; i < hits.m_collisionObjects.size(); ++i) {
    const btCollisionObject* o = hits.m_collisionObjects[i];
    int id = world.object_id_of(o);
    if (id < 0 && o == world.table_body()) id = -2;
    if (id == -1) continue;
    if (hits.m_hitFractions[i] < best_fraction) {
      best_fraction = hits.m_hitFractions[i];
      best = id;
    }
  }
  return best;
}

std::string name_of(const PhysicsWorld& world, int id) {
  for (const SimObject& o : world.objects())
    if (o.id == id) return o.name;
  return {};
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

// Angle between two orientations' z axes (how far an object has tipped).
double tilt_between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double c = std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

GraspSite probe_grasp_site(const PhysicsWorld& world, const Eigen::Vector3d& centre_m,
                           double angle_rad, double opening_m, double finger_width_m) {
  GraspSite site;
  site.opening_m = opening_m;
  site.finger_width_m = finger_width_m;
  const Eigen::Vector2d axis(std::cos(angle_rad), std::sin(angle_rad));
  const Eigen::Vector2d across(-axis.y(), axis.x());
  const Eigen::Vector2d c = centre_m.head<2>();
  constexpr double kStep_m = 0.002;
  const int n_along = std::max(1, static_cast<int>(std::lround(opening_m / kStep_m)));
  const int n_across = std::max(1, static_cast<int>(std::lround(finger_width_m / kStep_m)));
  std::map<int, std::vector<Eigen::Vector2d>> hits;  // (along, across) of each hit
  for (int i = 0; i <= n_along; ++i) {
    const double a = -0.5 * opening_m + opening_m * i / n_along;
    for (int j = 0; j <= n_across; ++j) {
      const double b = -0.5 * finger_width_m + finger_width_m * j / n_across;
      const Eigen::Vector2d p = c + a * axis + b * across;
      ++site.rays;
      const int id = first_hit(world, p.x(), p.y());
      if (id >= 0) hits[id].emplace_back(a, b);
    }
  }
  int best = -1;
  std::size_t best_n = 0;
  for (const auto& [id, pts] : hits) {
    site.hits_by_object[name_of(world, id)] = static_cast<int>(pts.size());
    if (pts.size() > best_n) {
      best_n = pts.size();
      best = id;
    }
  }
  if (best >= 0) {
    const auto& pts = hits.at(best);
    site.object = name_of(world, best);
    site.object_fraction = static_cast<double>(pts.size()) / site.rays;
    double a0 = 1e9, a1 = -1e9, b0 = 1e9, b1 = -1e9;
    for (const Eigen::Vector2d& p : pts) {
      a0 = std::min(a0, p.x());
      a1 = std::max(a1, p.x());
      b0 = std::min(b0, p.y());
      b1 = std::max(b1, p.y());
    }
    site.along_extent_m = a1 - a0 + kStep_m;
    site.across_extent_m = b1 - b0 + kStep_m;
    site.along_offset_m = 0.5 * (a0 + a1);
    site.nearest_object_m = 0.0;
    site.nearest_object = site.object;
    return site;
  }
  // Nothing between the fingers: how far is the nearest object (rings of rays)?
  for (double r = 0.005; r <= 0.1001; r += 0.005) {
    const int n = std::max(12, static_cast<int>(std::ceil(2 * std::numbers::pi * r / 0.004)));
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * std::numbers::pi * k / n;
      const int id = first_hit(world, c.x() + r * std::cos(phi), c.y() + r * std::sin(phi));
      if (id >= 0) {
        site.nearest_object_m = r;
        site.nearest_object = name_of(world, id);
        return site;
      }
    }
  }
  return site;
}

Json to_json(const GraspSite& s) {
  return {{"opening_m", q(s.opening_m)},
          {"finger_width_m", q(s.finger_width_m)},
          {"rays", s.rays},
          {"hits_by_object", s.hits_by_object},
          {"object", s.object},
          {"object_fraction", q(s.object_fraction)},
          {"along_extent_m", q(s.along_extent_m)},
          {"across_extent_m", q(s.across_extent_m)},
          {"along_offset_m", q(s.along_offset_m)},
          {"nearest_object_m", q(s.nearest_object_m)},
          {"nearest_object", s.nearest_object}};
}

AttemptEvidence::AttemptEvidence(const PhysicsWorld& world, const FingerBodies& fingers,
                                 double t0_s)
    : fingers_(fingers), t0_s_(t0_s), replay_(world, fingers) {
  objects_ = Json::array();
  for (const SimObject& o : world.objects()) {
    start_poses_[o.id] = o.T_base_object;
    const btRigidBody* rb = btRigidBody::upcast(o.body);
    const double inv_mass = rb != nullptr ? static_cast<double>(rb->getInvMass()) : 0.0;
    objects_.push_back({{"id", o.id},
                        {"name", o.name},
                        {"mass_kg", inv_mass > 0 ? q(1.0 / inv_mass) : 0.0},
                        {"friction", q(o.body->getFriction())}});
  }
  columns_ = Json::object();
  // The constraint solver's settings: Bullet's multibody world does not report the
  // iterations each step used (its per-island analytics stay empty), so the evidence
  // states the cap and the residual at which the solver may stop earlier.
  auto& dynamics = const_cast<PhysicsWorld&>(world).dynamics();  // reading settings only
  solver_ = {{"iterations_cap", dynamics.getSolverInfo().m_numIterations},
             {"residual_threshold",
              static_cast<double>(dynamics.getSolverInfo().m_leastSquaresResidualThreshold)}};
  // Bullet's contact friction is the product of the two bodies' (its default combiner).
  if (!fingers.left.empty()) finger_friction_ = q(fingers.left.front()->getFriction());
}

void AttemptEvidence::start_lift(const PhysicsWorld& world) {
  if (fingers_.left.empty()) return;
  const Eigen::Isometry3d T_finger = to_eigen(fingers_.left.front()->getWorldTransform());
  for (const SimObject& o : world.objects()) {
    T_finger_object_at_lift_[o.id] = T_finger.inverse() * o.T_base_object;
    for (Json& facts : objects_)
      if (facts["id"] == o.id) facts["friction_at_lift"] = q(o.body->getFriction());
  }
}

void AttemptEvidence::sample(const PhysicsWorld& world, const Eigen::Isometry3d& T_base_tool,
                             const GripperState& gripper, const ControlCommand& command,
                             const std::optional<WorldGrasp>& target) {
  const double t = world.clock().now_s() - t0_s_;
  if (command.stage != last_stage_) {
    stages_.push_back({{"t_s", q(t)}, {"stage", to_string(command.stage)}});
    last_stage_ = command.stage;
  }
  // Each finger's contacts with objects (force, points, the object pushed hardest)
  // and with the table; the deepest penetration of any contact involving an object.
  struct Finger {
    double force_n = 0;
    int points = 0, table_points = 0;
    std::map<int, double> force_by_object;
    Eigen::Vector3d contact_sum_m = Eigen::Vector3d::Zero();  // object-side contact points
  } left, right;
  const auto is_left = [&](const btCollisionObject* o) {
    return std::find(fingers_.left.begin(), fingers_.left.end(), o) != fingers_.left.end();
  };
  std::vector<const btCollisionObject*> both = fingers_.left;
  both.insert(both.end(), fingers_.right.begin(), fingers_.right.end());
  auto& dynamics = const_cast<PhysicsWorld&>(world).dynamics();  // the scan only reads
  btDispatcher& dispatcher = *dynamics.getDispatcher();
  const double step_s = world.step_s();
  for_each_outside_contact(dispatcher, both, nullptr, [&](const OutsideContact& c) {
    if (c.point->getDistance() > kTouchDistance_m) return;
    Finger& f = is_left(c.ours) ? left : right;
    if (c.other == world.table_body()) {
      ++f.table_points;
      return;
    }
    const int id = world.object_id_of(c.other);
    if (id < 0) return;
    const double force_n = static_cast<double>(c.point->getAppliedImpulse()) / step_s;
    ++f.points;
    f.force_n += force_n;
    f.force_by_object[id] += force_n;
    const btVector3& p_m =
        c.ours_is_body0 ? c.point->getPositionWorldOnB() : c.point->getPositionWorldOnA();
    f.contact_sum_m += Eigen::Vector3d(static_cast<double>(p_m.x()), static_cast<double>(p_m.y()),
                                       static_cast<double>(p_m.z()));
  });
  double penetration_m = 0.0;
  std::string penetration_with;  // what an object penetrates deepest: finger, table, object, robot
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    if (world.object_id_of(a) < 0) std::swap(a, b);
    if (world.object_id_of(a) < 0) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const double depth_m = -static_cast<double>(m->getContactPoint(k).getDistance());
      if (depth_m <= penetration_m) continue;
      penetration_m = depth_m;
      penetration_with = world.object_id_of(b) >= 0                             ? "object"
                         : b == world.table_body()                              ? "table"
                         : std::find(both.begin(), both.end(), b) != both.end() ? "finger"
                                                                                : "robot";
    }
  }
  // The object the grasp is aimed at: the one nearest the target, once there is one.
  int focus = -1;
  const SimObject* focus_obj = nullptr;
  std::vector<SimObject> objects = world.objects();
  if (target) {
    double best = 1e9;
    for (const SimObject& o : objects) {
      const double d =
          (o.T_base_object.translation().head<2>() - target->position_m.head<2>()).norm();
      if (d < best) {
        best = d;
        focus = o.id;
        focus_obj = &o;
      }
    }
  }
  const auto pushed_hardest = [](const Finger& f) {
    int id = -1;
    double best = -1;
    for (const auto& [oid, n] : f.force_by_object)
      if (n > best) {
        best = n;
        id = oid;
      }
    return id;
  };
  Json& c = columns_;
  const auto push = [&c](const char* key, const Json& v) { c[key].push_back(v); };
  const Eigen::Vector3d p = T_base_tool.translation();
  push("t_s", q(t));
  push("tool_xyz_m", {q(p.x()), q(p.y()), q(p.z())});
  push("tool_yaw_rad", q(yaw_of(T_base_tool)));
  const Eigen::Vector3d v = command.v_base_tool.linear_mps;
  push("cmd_v_mps", {q(v.x()), q(v.y()), q(v.z())});
  push("width_m", q(gripper.width_m));
  push("width_cmd_m", command.gripper == GripperCommandKind::width ? Json(q(command.gripper_value))
                                                                   : Json(nullptr));
  push("force_cmd_n", command.gripper == GripperCommandKind::width
                          ? Json(q(command.gripper_force_limit_n))
                          : Json(nullptr));
  push("left_force_n", q(left.force_n));
  push("right_force_n", q(right.force_n));
  push("left_points", left.points);
  push("right_points", right.points);
  push("left_object", pushed_hardest(left));
  push("right_object", pushed_hardest(right));
  // Where on the object each finger touches: the centroid of its contact points.
  for (const auto& [key, f] : {std::pair<const char*, const Finger*>{"left_contact_xyz_m", &left},
                               {"right_contact_xyz_m", &right}}) {
    if (f->points == 0) {
      push(key, nullptr);
      continue;
    }
    const Eigen::Vector3d m = f->contact_sum_m / f->points;
    push(key, {q(m.x()), q(m.y()), q(m.z())});
  }
  push("fingers_table_points", left.table_points + right.table_points);
  push("penetration_m", q(penetration_m));
  push("penetration_with", penetration_with);
  if (target) {
    const Eigen::Vector3d g = target->position_m;
    push("target", {q(g.x()), q(g.y()), q(g.z()), q(target->angle_rad), q(target->width_m)});
  } else {
    push("target", nullptr);
  }
  // The candidate the controller tracks, in the pixels of the frame it last used.
  if (command.target_px)
    push("target_px", {q(command.target_px->u_px), q(command.target_px->v_px)});
  else
    push("target_px", nullptr);
  push("focus_object", focus);
  if (focus_obj != nullptr) {
    const Eigen::Vector3d o = focus_obj->T_base_object.translation();
    const btRigidBody* rb = btRigidBody::upcast(focus_obj->body);
    const double speed =
        rb != nullptr ? static_cast<double>(rb->getLinearVelocity().length()) : 0.0;
    push("focus_xyz_m", {q(o.x()), q(o.y()), q(o.z())});
    push("focus_tilt_rad", q(tilt_between(start_poses_.count(focus) ? start_poses_.at(focus)
                                                                    : focus_obj->T_base_object,
                                          focus_obj->T_base_object)));
    push("focus_speed_mps", q(speed));
    const auto it = T_finger_object_at_lift_.find(focus);
    if (it != T_finger_object_at_lift_.end() && !fingers_.left.empty()) {
      const Eigen::Isometry3d T_fo =
          to_eigen(fingers_.left.front()->getWorldTransform()).inverse() * focus_obj->T_base_object;
      push("slip_m", q((T_fo.translation() - it->second.translation()).norm()));
      push("slip_rad",
           q(Eigen::AngleAxisd(it->second.linear().transpose() * T_fo.linear()).angle()));
    } else {
      push("slip_m", nullptr);
      push("slip_rad", nullptr);
    }
  } else {
    for (const char* k : {"focus_xyz_m", "focus_tilt_rad", "focus_speed_mps", "slip_m", "slip_rad"})
      push(k, nullptr);
  }
  ++cycles_;
}

void AttemptEvidence::write(const std::filesystem::path& evidence_dir,
                            const std::string& name) const {
  const std::vector<AttemptReplay::MeshFile> meshes = replay_.mesh_files();
  // The meshes first: a reader that finds the evidence finds its meshes.
  for (const AttemptReplay::MeshFile& m : meshes) store_mesh_once(evidence_dir, m.hash, m.text);
  const Json evidence = {{"cycles", cycles_},
                         {"finger_friction", finger_friction_},
                         {"solver", solver_},
                         {"objects", objects_},
                         {"stages", stages_},
                         {"series", columns_},
                         {"replay", replay_.to_json(meshes)}};
  write_text_atomically(evidence_dir / name, evidence.dump() + "\n");
}

}  // namespace ggtwin::sim
