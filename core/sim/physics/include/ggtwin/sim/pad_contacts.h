// The touch sense of a two-pad gripper in the twin: per pad, whether it touches
// something other than its own robot and the normal force it presses with, read from
// the Bullet contact manifolds of the previous physics step. A gripper plugin calls
// sense() once per step from its world participant (PhysicsWorld::add_participant),
// on the world's stepping thread, and publishes the reading to state() itself.
//
// It also keeps the pads' contact points alive until the bodies drift breaking_m
// apart. Bullet drops a manifold point once the bodies separate by the manifold's
// breaking threshold (2 % of the smaller shape's size: 0.56 mm for a pad), and its
// float GJK often finds no fresh point for a millimetre pad squeezing a cylinder or a
// face turned off the world's axes, so a held object falls in mid-lift. A rubber pad
// does not let go so.
#pragma once

#include <array>
#include <memory>

class btCollisionObject;

namespace ggtwin::sim {

class PhysicsWorld;
class RobotMultiBody;

struct PadReading {
  bool contact = false;  // anything within contact_distance_m
  double force_n = 0.0;  // the normal force of those contacts over the last step
};

struct PadContactOptions {
  double contact_distance_m = 0.002;  // a pad within this of something touches it
  double breaking_m = 0.004;          // at most 0.02; 0: Bullet's own threshold
};

class PadContacts {
 public:
  // `pad_links`: the left and right pad links of `robot`, which must have colliders
  // (InputError otherwise). The world and robot must outlive this.
  PadContacts(PhysicsWorld& world, const RobotMultiBody& robot, std::array<int, 2> pad_links,
              PadContactOptions options = {});

  // Left and right, for the step of dt_s just taken.
  [[nodiscard]] std::array<PadReading, 2> sense(double dt_s);

 private:
  void hold_contacts() const;

  PhysicsWorld* world_;
  const RobotMultiBody* robot_;
  std::array<const btCollisionObject*, 2> pad_{};
  PadContactOptions options_;
};

}  // namespace ggtwin::sim
