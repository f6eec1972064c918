#include "ggtwin/sim/grasp_collision.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>
#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/finger_side.h"
#include "ggtwin/sim/object_shape.h"

namespace ggtwin::sim {
namespace {

Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// Rotation taking z to Bullet's up axis `axis` (0 = x, 1 = y, 2 = z).
Eigen::Isometry3d z_to_axis(int axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (axis == 0)
    T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (axis == 1)
    T.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}

// One convex piece of an obstacle, placed in the base frame (with its AABB).
using Geometry = std::unique_ptr<fcl::CollisionObjectd>;

}  // namespace

struct GraspCollisionChecker::Impl {
  struct Part {
    std::string part;
    Eigen::Isometry3d T_tool_box;
    Eigen::Vector3d size_m;
    std::shared_ptr<fcl::CollisionGeometryd> shape;  // a box, a cylinder or a sphere
    GripperBox::Shape kind = GripperBox::Shape::box;
    int side = -1;  // 0 left, 1 right finger; -1 fixed to the tool (palm, camera)
    // A pad on its sliding joint moves by the joint's position along axis_tool (the
    // motor's, or m q + offset for a mimic joint); any other finger box (a linkage's)
    // is placed by the model's kinematics at the motor position for the opening.
    int dof = -1;
    Eigen::Vector3d axis_tool = Eigen::Vector3d::Zero();
    bool mimic = false;
    double multiplier = 1.0, offset = 0.0;
    int link = -1;
    Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  };
  struct Obstacle {
    int id = -1;
    std::string name;
    std::vector<Geometry> pieces;
  };
  std::vector<Part> parts;
  std::vector<Obstacle> obstacles;
  std::optional<RobotModel> model;  // for linkage fingers only
  std::vector<FingerSide> sides;    // left, right
  int tool = 0;

  // The box in the tool frame with the fingers at `opening_m`.
  [[nodiscard]] Eigen::Isometry3d place(const Part& p, double opening_m) const {
    if (p.side < 0) return p.T_tool_box;  // palm, camera
    const FingerSide& s = sides[static_cast<std::size_t>(p.side)];
    const double q_motor = s.motor_for(0.5 * opening_m);
    if (p.dof >= 0) {  // a pad on its sliding joint: moved by the joint's own position
      Eigen::Isometry3d T = p.T_tool_box;
      T.translation() += (p.mimic ? p.multiplier * q_motor + p.offset : q_motor) * p.axis_tool;
      return T;
    }
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model->dof());
    q[s.motor_dof()] = q_motor;
    const auto T = model->forward_kinematics(model->with_mimics(q));
    return T[static_cast<std::size_t>(tool)].inverse() * T[static_cast<std::size_t>(p.link)] *
           p.T_link_shape;
  }

  void add(Obstacle& o, const btCollisionShape& shape, const Eigen::Isometry3d& T) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    Eigen::Isometry3d T_geom = T;
    switch (shape.getShapeType()) {
      case COMPOUND_SHAPE_PROXYTYPE: {
        const auto& c = static_cast<const btCompoundShape&>(shape);
        for (int i = 0; i < c.getNumChildShapes(); ++i)
          add(o, *c.getChildShape(i), T * to_eigen(c.getChildTransform(i)));
        return;
      }
      case BOX_SHAPE_PROXYTYPE: {
        const auto& b = static_cast<const btBoxShape&>(shape);
        g = std::make_shared<fcl::Boxd>(2.0 * to_eigen(b.getHalfExtentsWithMargin()));
        break;
      }
      case SPHERE_SHAPE_PROXYTYPE:
        g = std::make_shared<fcl::Sphered>(
            static_cast<double>(static_cast<const btSphereShape&>(shape).getRadius()));
        break;
      case CYLINDER_SHAPE_PROXYTYPE: {
        const auto& c = static_cast<const btCylinderShape&>(shape);
        const int up = c.getUpAxis();
        const Eigen::Vector3d h = to_eigen(c.getHalfExtentsWithMargin());
        g = std::make_shared<fcl::Cylinderd>(h[(up + 1) % 3], 2.0 * h[up]);
        T_geom = T * z_to_axis(up);
        break;
      }
      case CAPSULE_SHAPE_PROXYTYPE: {
        const auto& c = static_cast<const btCapsuleShape&>(shape);
        g = std::make_shared<fcl::Capsuled>(static_cast<double>(c.getRadius()),
                                            2.0 * static_cast<double>(c.getHalfHeight()));
        T_geom = T * z_to_axis(c.getUpAxis());
        break;
      }
      case CONVEX_HULL_SHAPE_PROXYTYPE: {
        const auto& h = static_cast<const btConvexHullShape&>(shape);
        btConvexHullComputer hc;
        std::vector<btVector3> pts;
        for (int i = 0; i < h.getNumPoints(); ++i) pts.push_back(h.getScaledPoint(i));
        if (hc.compute(&pts[0].x(), static_cast<int>(sizeof(btVector3)),
                       static_cast<int>(pts.size()), 0, 0) < 0 ||
            hc.faces.size() == 0)
          throw InputError("grasp collision: degenerate convex hull of '" + o.name + "'");
        auto verts = std::make_shared<std::vector<Eigen::Vector3d>>();
        for (int i = 0; i < hc.vertices.size(); ++i) verts->push_back(to_eigen(hc.vertices[i]));
        auto faces = std::make_shared<std::vector<int>>();
        for (int f = 0; f < hc.faces.size(); ++f) {
          std::vector<int> idx;
          const btConvexHullComputer::Edge* e0 = &hc.edges[hc.faces[f]];
          const btConvexHullComputer::Edge* e = e0;
          do {
            idx.push_back(e->getSourceVertex());
            e = e->getNextEdgeOfFace();
          } while (e != e0);
          faces->push_back(static_cast<int>(idx.size()));
          faces->insert(faces->end(), idx.begin(), idx.end());
        }
        g = std::make_shared<fcl::Convexd>(verts, hc.faces.size(), faces);
        break;
      }
      default:
        throw InputError("grasp collision: object '" + o.name + "' has an unsupported shape (" +
                         shape.getName() + ")");
    }
    g->computeLocalAABB();
    auto piece = std::make_unique<fcl::CollisionObjectd>(g, fcl::Transform3d(T_geom.matrix()));
    piece->computeAABB();
    o.pieces.push_back(std::move(piece));
  }

  // The first part (in `parts` order) colliding at this tool pose and opening.
  GraspCollision check(const Eigen::Isometry3d& T_base_tool, double opening_m) const {
    GraspCollision out;
    fcl::CollisionRequestd request;
    for (const Part& p : parts) {
      const Eigen::Isometry3d T_tool_box = place(p, opening_m);
      fcl::CollisionObjectd box(
          p.shape, fcl::Transform3d(Eigen::Isometry3d(T_base_tool * T_tool_box).matrix()));
      box.computeAABB();
      for (const Obstacle& o : obstacles) {
        for (const Geometry& g : o.pieces) {
          if (!box.getAABB().overlap(g->getAABB())) continue;
          fcl::CollisionResultd result;
          if (fcl::collide(&box, g.get(), request, result) > 0) {
            out.collides = true;
            out.part = p.part;
            out.object_id = o.id;
            out.object_name = o.name;
            return out;
          }
        }
      }
    }
    return out;
  }
};

GraspCollisionChecker::GraspCollisionChecker(const RobotModel& model, const GripperLinks& links)
    : impl_(std::make_unique<Impl>()) {
  const int tool = model.link_index(links.tool_link);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.dof());
  const auto T0 = model.forward_kinematics(q0);
  const Eigen::Isometry3d T_tool_root = T0[static_cast<std::size_t>(tool)].inverse();
  impl_->tool = tool;
  auto add_link = [&](int link, const std::string& part, int side, int joint) {
    const RobotLink& l = model.links()[static_cast<std::size_t>(link)];
    for (const RobotShape& s : l.collisions) {
      Impl::Part p;
      // Cylinders lie along their frame's z in URDF and in FCL alike; size_m is the
      // shape's bounding box for those who draw the hand.
      switch (s.kind) {
        case RobotShape::Kind::box:
          p.shape = std::make_shared<fcl::Boxd>(s.size_m);
          p.size_m = s.size_m;
          break;
        case RobotShape::Kind::cylinder:
          p.shape = std::make_shared<fcl::Cylinderd>(s.size_m.x(), s.size_m.z());
          p.kind = GripperBox::Shape::cylinder;
          p.size_m = {2.0 * s.size_m.x(), 2.0 * s.size_m.x(), s.size_m.z()};
          break;
        case RobotShape::Kind::sphere:
          p.shape = std::make_shared<fcl::Sphered>(s.size_m.x());
          p.kind = GripperBox::Shape::sphere;
          p.size_m = Eigen::Vector3d::Constant(2.0 * s.size_m.x());
          break;
        case RobotShape::Kind::mesh:
          throw InputError("robot '" + model.name() + "' link '" + l.name +
                           "': grasp collision checks take boxes, cylinders and spheres for "
                           "the gripper, not meshes");
      }
      p.part = part;
      p.T_tool_box = T_tool_root * T0[static_cast<std::size_t>(link)] * s.T_link_shape;
      p.side = side;
      p.link = link;
      p.T_link_shape = s.T_link_shape;
      if (joint >= 0) {
        const RobotJoint& j = model.joints()[static_cast<std::size_t>(joint)];
        p.dof = j.dof;
        p.axis_tool = (T_tool_root * T0[static_cast<std::size_t>(link)]).linear() * j.axis;
        p.mimic = j.mimic_dof >= 0;
        p.multiplier = j.mimic_multiplier;
        p.offset = j.mimic_offset;
      }
      impl_->parts.push_back(p);
    }
  };
  const std::string pads[2] = {links.left_pad_link, links.right_pad_link};
  const std::string joints[2] = {links.left_finger_joint, links.right_finger_joint};
  for (int k = 0; k < 2; ++k) {
    const int ji = model.joint_index(joints[k]);
    const RobotJoint& j = model.joints()[static_cast<std::size_t>(ji)];
    impl_->sides.emplace_back(model, joints[k], pads[k], links.tool_link);
    const int pad_link = impl_->sides.back().pad_link();
    const char* part = k == 0 ? "finger_left" : "finger_right";
    // A pad right on a sliding finger joint moves along it; anything else (a linkage)
    // is placed by the kinematics.
    const bool slides = j.type == RobotJoint::Type::prismatic && j.child_link == pad_link;
    if (!slides && !impl_->model) impl_->model = model;
    add_link(pad_link, part, k, slides ? ji : -1);
  }
  // The palm: the tool link and, through fixed joints, its ancestors up to the hand's root.
  for (int link = tool;;) {
    add_link(link, "palm", -1, -1);
    const RobotLink& l = model.links()[static_cast<std::size_t>(link)];
    if (links.palm_root_link.empty() || l.name == links.palm_root_link) break;
    const int parent_joint = l.parent_joint;
    const RobotJoint* j =
        parent_joint < 0 ? nullptr : &model.joints()[static_cast<std::size_t>(parent_joint)];
    if (j == nullptr || j->type != RobotJoint::Type::fixed)
      throw InputError("robot '" + model.name() + "': the hand's root link '" +
                       links.palm_root_link + "' is not fixed above the tool link '" +
                       links.tool_link + "'");
    link = j->parent_link;
  }
  if (!links.camera_link.empty()) add_link(model.link_index(links.camera_link), "camera", -1, -1);
}

GraspCollisionChecker::~GraspCollisionChecker() = default;
GraspCollisionChecker::GraspCollisionChecker(GraspCollisionChecker&&) noexcept = default;
GraspCollisionChecker& GraspCollisionChecker::operator=(GraspCollisionChecker&&) noexcept = default;

std::vector<GripperBox> GraspCollisionChecker::gripper_boxes(double opening_m) const {
  std::vector<GripperBox> out;
  for (const auto& p : impl_->parts) {
    GripperBox b;
    b.part = p.part;
    b.T_tool_box = impl_->place(p, opening_m);
    b.size_m = p.size_m;
    b.shape = p.kind;
    out.push_back(b);
  }
  return out;
}

void GraspCollisionChecker::clear_obstacles() { impl_->obstacles.clear(); }

void GraspCollisionChecker::add_shape(int id, const std::string& name,
                                      const btCollisionShape& shape,
                                      const Eigen::Isometry3d& T_base_shape) {
  Impl::Obstacle o;
  o.id = id;
  o.name = name;
  impl_->add(o, shape, T_base_shape);
  impl_->obstacles.push_back(std::move(o));
}

void GraspCollisionChecker::add_world(const PhysicsWorld& world, bool include_table) {
  for (const SimObject& o : world.objects()) {
    if (o.body == nullptr) continue;
    add_shape(o.id, o.name, *o.body->getCollisionShape(), to_eigen(o.body->getWorldTransform()));
  }
  if (include_table) {
    if (const btCollisionObject* t = world.table_body())
      add_shape(-1, "table", *t->getCollisionShape(), to_eigen(t->getWorldTransform()));
  }
}

void GraspCollisionChecker::add_object(int id, const ObjectSpec& spec,
                                       const Eigen::Isometry3d& T_base_object) {
  const std::unique_ptr<ObjectShape> shape = build_object_shape(spec);
  add_shape(id, spec.name, *shape->compound, T_base_object * to_eigen(shape->T_object_com));
}

void GraspCollisionChecker::add_table(double top_z_m, const Eigen::Vector2d& center_xy_m,
                                      const Eigen::Vector2d& size_xy_m) {
  const double thickness = 0.05;
  btBoxShape box(btVector3(static_cast<btScalar>(0.5 * size_xy_m.x()),
                           static_cast<btScalar>(0.5 * size_xy_m.y()),
                           static_cast<btScalar>(0.5 * thickness)));
  box.setMargin(0.0f);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(center_xy_m.x(), center_xy_m.y(), top_z_m - 0.5 * thickness);
  add_shape(-1, "table", box, T);
}

int GraspCollisionChecker::obstacle_count() const {
  return static_cast<int>(impl_->obstacles.size());
}

GraspCollision GraspCollisionChecker::check_pose(const Eigen::Isometry3d& T_base_tool,
                                                 double opening_m) const {
  return impl_->check(T_base_tool, opening_m);
}

GraspCollision GraspCollisionChecker::check_approach(const Eigen::Isometry3d& T_base_tool,
                                                     double opening_m, double pregrasp_height_m,
                                                     double step_m) const {
  if (!(step_m > 0.0)) throw InputError("grasp collision: approach step must be positive");
  const double h = std::max(0.0, pregrasp_height_m);
  const int n = static_cast<int>(std::ceil(h / step_m - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double travelled = std::min(h, i * step_m);
    const Eigen::Isometry3d T =
        T_base_tool * Eigen::Translation3d(0.0, 0.0, -(h - travelled));  // back along tool -z
    GraspCollision c = impl_->check(T, opening_m);
    if (c.collides) {
      c.travelled_m = travelled;
      c.remaining_m = h - travelled;
      return c;
    }
  }
  return {};
}

}  // namespace ggtwin::sim
