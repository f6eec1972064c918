// The lift test (close, begin, lift + hold, end) of a two-finger grasp, on any
// PhysicsWorld through its interface (objects, contacts in its dynamics world, the table
// body, object heights).
#pragma once

#include <LinearMath/btTransform.h>

#include <map>
#include <string>

#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {

struct LiftTestOptions {
  double min_height_m = 0.02;         // lowest point of the object above the table top
  double contact_distance_m = 0.002;  // a contact point this close counts as touching
  double max_slip_m = 0.05;           // more slip than this (in the finger frame) fails
};

// The lift test's verdict and the physical quantities behind it.
struct LiftOutcome {
  bool success = false;
  std::string reason;  // "held", or why not, e.g. "object touches the table"
  int object_id = -1;  // the object the test judged (-1: none near the fingers)
  std::string object_name;
  bool touches_left = false, touches_right = false, touches_table = false;
  double force_left_n = 0.0;  // normal contact force finger -> object, last step
  double force_right_n = 0.0;
  double height_m = 0.0;  // lowest point of the object above the table top
  double lift_m = 0.0;    // rise of the object's origin since begin
  double slip_m = 0.0;    // motion of the object in the left finger's frame since begin
};

class LiftTest {
 public:
  // Call once the fingers have closed on the object, before lifting: remembers every
  // object's pose in the left finger's frame (for slip) and its height (for lift).
  void begin(const PhysicsWorld& world, const FingerBodies& fingers);
  // Call after lifting to the start height and the hold time. Judges the object in
  // contact with both fingers (else the one touching a finger, else -1): success when
  // it touches both fingers, not the table, is min_height_m above the table top and
  // slipped at most max_slip_m. Without begin, lift_m and slip_m are 0.
  [[nodiscard]] LiftOutcome end(PhysicsWorld& world, const FingerBodies& fingers,
                                const LiftTestOptions& options = {}) const;

 private:
  std::map<int, btTransform> start_;  // object id -> T_leftfinger_object
  std::map<int, double> start_z_;
};

}  // namespace ggtwin::sim
