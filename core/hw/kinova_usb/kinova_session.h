// A connection to a Mico through the Kinova USB API, shared by the rig's kinova
// plugins through its SharedResources (`acquire`): opened by the first that asks,
// closed when the last lets go. A 100 Hz thread sends one
// CARTESIAN_VELOCITY point per tick (the arm's twist while fresh, zero otherwise, plus
// the fingers' velocity) and reads the tool pose and finger positions. Once the API
// fails, or the pose read is not finite or frozen, every tick from that one on sends
// zero, and error() says why.
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "ggtwin/hw/dynamic_library.h"
#include "ggtwin/hw/frozen_reading.h"
#include "ggtwin/hw/periodic_thread.h"
#include "ggtwin/shared_resources.h"
#include "ggtwin/twist.h"
#include "kinova_api.h"

namespace ggtwin::kinova {

struct SessionOptions {
  std::string library = "Kinova.API.USBCommandLayerUbuntu.so";
  double rate_hz = 100.0;           // the Mico's controller wants a point every 10 ms
  double command_timeout_s = 0.05;  // older twist commands count as stopped
  double finger_gain_per_s = 4.0;   // finger position loop: velocity = gain * error
  double finger_max_rate = 3000.0;  // finger units per second
  // A pose reading that stays bit-for-bit the same this long while the arm is told to
  // move faster than frozen_pose_min_mps is a frozen reading: the run ends.
  double frozen_pose_timeout_s = 0.5;
  double frozen_pose_min_mps = 0.005;
};

class Session {
 public:
  // Opens a session (InitAPI, StartControlAPI, SetCartesianControl). Throws
  // InputError for a missing library, symbol or arm.
  static std::shared_ptr<Session> open(const SessionOptions& options);
  // The rig's session from `shared` (opened with `options` by the first plugin that
  // asks), or a session of its own where there is no rig (`shared` null).
  static std::shared_ptr<Session> acquire(SharedResources* shared, const SessionOptions& options);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();  // zero velocity, StopControlAPI, CloseAPI

  void command_twist(const Twist& v_base_tool);
  void stop_twist();
  void command_finger_velocity(double units_per_s);
  void command_finger_target(double units);
  // Latest reading of GetCartesianPosition (pose in Kinova's base frame, ThetaX/Y/Z as
  // X-Y-Z Euler angles, as kinova-ros reads them) and of the fingers.
  [[nodiscard]] CartesianPosition position() const;
  // An API failure seen by the command thread, empty when none.
  [[nodiscard]] std::string error() const;
  [[nodiscard]] const SessionOptions& options() const { return options_; }

 private:
  explicit Session(const SessionOptions& options);
  void tick();
  void read_position();
  // Sets error_ when the reading is frozen (frozen_reading.h) while the arm is told to
  // move at `v`. Called with state_mutex_ held.
  void check_pose_moves(const Twist& v);
  int send_zero();  // with api_mutex_ held
  void close() noexcept;

  SessionOptions options_;
  hw::DynamicLibrary lib_;
  InitApiFn* init_api_ = nullptr;
  CloseApiFn* close_api_ = nullptr;
  StartControlApiFn* start_control_ = nullptr;
  StopControlApiFn* stop_control_ = nullptr;
  SetCartesianControlFn* set_cartesian_control_ = nullptr;
  SendBasicTrajectoryFn* send_basic_trajectory_ = nullptr;
  GetCartesianPositionFn* get_cartesian_position_ = nullptr;

  std::mutex api_mutex_;  // the API is called from one thread at a time
  mutable std::mutex state_mutex_;
  CartesianPosition position_{};
  std::string error_;
  hw::FreshCommand<Twist> twist_;
  hw::FrozenReadingWatch frozen_;
  hw::FreshCommand<double> finger_velocity_;
  std::optional<double> finger_target_;
  bool api_open_ = false;
  hw::PeriodicThread thread_;
};

// T_base_tool from a Kinova Cartesian pose (Euler X-Y-Z: R = Rx * Ry * Rz).
Eigen::Isometry3d pose_from_kinova(const CartesianInfo& c);

}  // namespace ggtwin::kinova
