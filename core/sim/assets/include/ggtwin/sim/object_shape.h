// Builds an ObjectSpec's Bullet collision shape: a btCompoundShape of convex children
// (primitives, btConvexHullShape for hulls and meshes), re-centred on the centre of
// mass, with the principal inertia for the object's mass (parts weigh by volume).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "ggtwin/sim/object_spec.h"

namespace ggtwin::sim {

struct ObjectShape {
  std::unique_ptr<btCompoundShape> compound;                // children in the COM frame
  std::vector<std::unique_ptr<btCollisionShape>> children;  // owned by this struct
  btTransform T_object_com;        // the COM/principal frame in the object frame
  btVector3 inertia_kgm2;          // principal moments for spec.mass_kg
  double bounding_radius_m = 0.0;  // about the object origin
  // Per compound child: the fraction of its pixels that return no depth (the part's
  // no_return_fraction, else the object's).
  std::vector<double> child_no_return_fraction;
};

// Convex margin of every child shape (Bullet's default 4 cm is far too big for
// centimetre objects).
inline constexpr double kObjectMargin_m = 0.001;

// Throws InputError for an unreadable mesh or a degenerate hull, naming spec.source.
std::unique_ptr<ObjectShape> build_object_shape(const ObjectSpec& spec);

}  // namespace ggtwin::sim
