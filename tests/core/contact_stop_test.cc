// When contact ends a controller's descent: on the tool force where the arm measures it
// (pushed up by at least the threshold), on finger contact where it does not.
#include <gtest/gtest.h>

#include "ggtwin/grasp_servo.h"

namespace {

TEST(ContactStop, UsesTheToolForceWhereMeasured) {
  ggtwin::Observation obs;
  obs.gripper.in_contact = true;  // a touch alone does not stop it
  obs.tool_force_n = Eigen::Vector3d(3.0, 0.0, 1.9);
  EXPECT_FALSE(ggtwin::contact_stops_descent(obs, 2.0));
  obs.tool_force_n = Eigen::Vector3d(0.0, 0.0, 2.0);
  obs.gripper.in_contact = false;
  EXPECT_TRUE(ggtwin::contact_stops_descent(obs, 2.0));
  obs.tool_force_n = Eigen::Vector3d(0.0, 0.0, -6.0);  // pulled down: not a collision below
  EXPECT_FALSE(ggtwin::contact_stops_descent(obs, 5.0));
}

TEST(ContactStop, FallsBackOnFingerContact) {
  ggtwin::Observation obs;
  EXPECT_FALSE(ggtwin::contact_stops_descent(obs, 2.0));
  obs.gripper.in_contact = true;
  EXPECT_TRUE(ggtwin::contact_stops_descent(obs, 2.0));
}

}  // namespace
