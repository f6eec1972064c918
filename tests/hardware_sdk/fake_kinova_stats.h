// What the stand-in Kinova USB API (fake_kinova.cc) lets a test see of the arm it
// simulates, through its extern "C" fake_kinova_stats().
#pragma once

extern "C" {
struct FakeKinovaStats {
  int initialized;        // InitAPI without CloseAPI
  int control_started;    // StartControlAPI without StopControlAPI
  int cartesian_control;  // SetCartesianControl called
  long points;            // accepted CARTESIAN_VELOCITY points
  long zero_points;       // of which all-zero arm velocity
  long nonzero_points;    // of which moving
  long points_since_last_nonzero;
  float last_velocity[6];               // the last point's X, Y, Z, ThetaX, ThetaY, ThetaZ
  float pose[6];                        // integrated pose (m, rad)
  float fingers;                        // finger 1 position, units
  long pose_reads;                      // GetCartesianPosition calls
  int pose_fault_active;                // FAKE_KINOVA_POSE_FAULT has begun
  long moving_points_after_pose_fault;  // points with arm velocity sent since then
};
}
