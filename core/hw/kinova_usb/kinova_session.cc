#include "kinova_session.h"

#include <algorithm>
#include <cmath>

#include "ggtwin/error.h"

namespace ggtwin::kinova {
namespace {

void check(int rc, const char* call) {
  if (rc != kNoErrorKinova) {
    throw InputError(std::string("Kinova USB API: ") + call + " failed with error code " +
                     std::to_string(rc) + (rc == 2001 ? " (no arm found on USB?)" : ""));
  }
}

}  // namespace

std::shared_ptr<Session> Session::open(const SessionOptions& options) {
  return std::shared_ptr<Session>(new Session(options));
}

std::shared_ptr<Session> Session::acquire(SharedResources* shared, const SessionOptions& options) {
  if (shared == nullptr) return open(options);
  return shared->acquire<Session>("kinova_usb", [&] { return open(options); });
}

Session::Session(const SessionOptions& options)
    : options_(options),
      lib_(options.library, "the Kinova USB API"),
      twist_(Twist::zero(), options.command_timeout_s),
      frozen_(options.frozen_pose_timeout_s, options.frozen_pose_min_mps),
      finger_velocity_(0.0, options.command_timeout_s) {
  lib_.resolve(init_api_, "InitAPI");
  lib_.resolve(close_api_, "CloseAPI");
  lib_.resolve(start_control_, "StartControlAPI");
  lib_.resolve(stop_control_, "StopControlAPI");
  lib_.resolve(set_cartesian_control_, "SetCartesianControl");
  lib_.resolve(send_basic_trajectory_, "SendBasicTrajectory");
  lib_.resolve(get_cartesian_position_, "GetCartesianPosition");
  check(init_api_(), "InitAPI");
  api_open_ = true;
  try {
    check(start_control_(), "StartControlAPI");
    check(set_cartesian_control_(), "SetCartesianControl");
    read_position();
    const std::string e = error();
    if (!e.empty()) throw InputError(e);
  } catch (...) {
    close();
    throw;
  }
  thread_.start(options_.rate_hz, [this] { tick(); });
}

Session::~Session() { close(); }

void Session::close() noexcept {
  thread_.stop();
  if (!api_open_) return;
  std::lock_guard lock(api_mutex_);
  send_zero();  // zero velocity, whatever the thread sent last
  stop_control_();
  close_api_();
  api_open_ = false;
}

void Session::command_twist(const Twist& v) { twist_.set(v); }
void Session::stop_twist() { twist_.reset(); }

void Session::command_finger_velocity(double units_per_s) {
  {
    std::lock_guard lock(state_mutex_);
    finger_target_.reset();
  }
  finger_velocity_.set(units_per_s);
}

void Session::command_finger_target(double units) {
  std::lock_guard lock(state_mutex_);
  finger_target_ = units;
}

CartesianPosition Session::position() const {
  std::lock_guard lock(state_mutex_);
  return position_;
}

std::string Session::error() const {
  std::lock_guard lock(state_mutex_);
  if (!error_.empty()) return error_;
  return thread_.error();
}

int Session::send_zero() {
  TrajectoryPoint p{};
  p.Position.Type = kCartesianVelocity;
  p.Position.HandMode = kVelocityMode;
  return send_basic_trajectory_(p);
}

void Session::read_position() {
  CartesianPosition pos{};
  int rc = 0;
  {
    std::lock_guard lock(api_mutex_);
    rc = get_cartesian_position_(pos);
  }
  std::lock_guard lock(state_mutex_);
  if (!error_.empty()) return;  // the first fault is the one reported
  if (rc != kNoErrorKinova) {
    error_ = "Kinova USB API: GetCartesianPosition failed with error code " + std::to_string(rc);
    return;
  }
  const CartesianInfo& c = pos.Coordinates;
  const float values[6] = {c.X, c.Y, c.Z, c.ThetaX, c.ThetaY, c.ThetaZ};
  if (!std::all_of(std::begin(values), std::end(values),
                   [](float x) { return std::isfinite(x); })) {
    error_ = "Kinova USB API: GetCartesianPosition returned a pose that is not finite (" +
             std::to_string(c.X) + ", " + std::to_string(c.Y) + ", " + std::to_string(c.Z) + ")";
    return;
  }
  position_ = pos;
}

void Session::check_pose_moves(const Twist& v) {
  const CartesianInfo& c = position_.Coordinates;
  const std::string frozen =
      frozen_.update({c.X, c.Y, c.Z, c.ThetaX, c.ThetaY, c.ThetaZ}, v.linear_mps.norm());
  if (!frozen.empty()) error_ = "Kinova USB API: " + frozen;
}

void Session::tick() {
  read_position();
  const Twist v = twist_.get();
  double finger_rate = 0.0;
  bool faulted = false;
  {
    std::lock_guard lock(state_mutex_);
    if (error_.empty()) check_pose_moves(v);
    faulted = !error_.empty();
    if (finger_target_) {
      finger_rate = options_.finger_gain_per_s * (*finger_target_ - position_.Fingers.Finger1);
    }
  }
  if (faulted) {  // in the very tick that saw the fault, and every one after
    std::lock_guard lock(api_mutex_);
    send_zero();
    return;
  }
  if (finger_rate == 0.0) finger_rate = finger_velocity_.get();
  finger_rate = std::clamp(finger_rate, -options_.finger_max_rate, options_.finger_max_rate);
  TrajectoryPoint p{};
  p.Position.Type = kCartesianVelocity;
  p.Position.CartesianPosition.X = static_cast<float>(v.linear_mps.x());
  p.Position.CartesianPosition.Y = static_cast<float>(v.linear_mps.y());
  p.Position.CartesianPosition.Z = static_cast<float>(v.linear_mps.z());
  p.Position.CartesianPosition.ThetaX = static_cast<float>(v.angular_radps.x());
  p.Position.CartesianPosition.ThetaY = static_cast<float>(v.angular_radps.y());
  p.Position.CartesianPosition.ThetaZ = static_cast<float>(v.angular_radps.z());
  p.Position.HandMode = kVelocityMode;
  p.Position.Fingers.Finger1 = static_cast<float>(finger_rate);
  p.Position.Fingers.Finger2 = static_cast<float>(finger_rate);
  int rc = 0;
  {
    std::lock_guard lock(api_mutex_);
    rc = send_basic_trajectory_(p);
  }
  if (rc != kNoErrorKinova) {
    std::lock_guard lock(state_mutex_);
    error_ = "Kinova USB API: SendBasicTrajectory failed with error code " + std::to_string(rc);
  }
}

Eigen::Isometry3d pose_from_kinova(const CartesianInfo& c) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(c.X, c.Y, c.Z);
  T.linear() = (Eigen::AngleAxisd(c.ThetaX, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(c.ThetaY, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(c.ThetaZ, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  return T;
}

}  // namespace ggtwin::kinova
