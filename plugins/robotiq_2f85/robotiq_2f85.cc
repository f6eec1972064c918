// Gripper "robotiq_2f85": a Robotiq 2F-85 adaptive gripper over Modbus RTU (libmodbus),
// register map in robotiq_registers.h, choices in NOTES.md. configure() opens the serial
// port and activates the gripper; a thread then reads the status at poll_rate_hz and
// writes the request whenever the command changes it. Velocity commands are emulated
// with position requests toward an end stop and go stale like the Kinova plugins' do;
// lost replies or a fault status stop the commanding and end the run with the reason.
#include <modbus.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "ggtwin/gripper_spec.h"
#include "ggtwin/hw/periodic_thread.h"
#include "robotiq_registers.h"

namespace {

namespace rq = ggtwin::robotiq;
using Clock = std::chrono::steady_clock;

// The 2F-85 as the datasheet gives it, and its pads as robots/robotiq_2f85/gripper.yaml
// models them (approximate: 22 mm wide, 8 mm thick, 38 mm long, the tips 10 mm past the
// tool point), so the real hand plans as its twin does; `description` reads that spec.
constexpr ggtwin::GripperGeometry k2F85Geometry{
    rq::kStrokeM,      // max_opening_m
    0.008,             // finger_thickness_m
    0.022,             // finger_width_m
    0.038,             // finger_length_m
    0.01,              // tip_below_tool_m
    rq::kMinForceN,    // grip_force_n: the weakest grip, a safe default
    rq::kMaxForceN,    // max_force_n
    rq::kMaxSpeedMps,  // max_speed_mps
};

// Standard serial rates: libmodbus quietly uses 9600 for a rate it does not know.
bool is_serial_rate(std::int64_t baud) {
  for (std::int64_t b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
    if (baud == b) return true;
  return false;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

class Robotiq2F85 final : public ggtwin::Gripper {
 public:
  ~Robotiq2F85() override { close(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    device_ = p.get_string("device", ggtwin::kRequired,
                           "the serial port the gripper is on, e.g. /dev/ttyUSB0");
    const std::int64_t baud =
        p.get_int("baud", 115200, "serial speed, 8N1 (the 2F-85 ships at 115200)");
    const std::int64_t slave_id =
        p.get_int("slave_id", 9, "the gripper's Modbus unit id (9 as shipped)");
    reply_timeout_s_ = p.get_double("reply_timeout_s", 0.1,
                                    "a request unanswered this long counts as a lost reply");
    const std::int64_t max_missed = p.get_int(
        "max_missed_replies", 3, "this many lost replies in a row end the run with the reason");
    poll_rate_hz_ =
        p.get_double("poll_rate_hz", 50.0, "status reads per second (commands go out with them)");
    command_timeout_s_ =
        p.get_double("command_timeout_s", 0.2,
                     "a velocity command older than this holds the fingers where they are");
    activation_timeout_s_ =
        p.get_double("activation_timeout_s", 5.0, "configure fails when activation takes longer");
    const std::int64_t closed = p.get_int(
        "closed_position", 230,
        "position count of closed fingers (0 mm); 0 counts is 85 mm open, linear between");
    max_speed_mps_ = p.get_double(
        "max_speed_mps", rq::kMaxSpeedMps,
        "finger speed limit, within the 2F-85's 0.02..0.15 m/s (speed byte linear over that)");
    width_speed_mps_ = p.get_double("width_speed_mps", std::min(0.1, max_speed_mps_),
                                    {"finger speed of width commands, at most max_speed_mps",
                                     "0.1 or max_speed_mps, the lower"});
    max_force_n_ = p.get_double(
        "max_force_n", rq::kMaxForceN,
        "grip force limit, within the 2F-85's 20..235 N (force byte linear over that)");
    grip_force_n_ =
        p.get_double("grip_force_n", rq::kMinForceN,
                     "the force velocity commands close with, and the hand's default grip");
    if (!is_serial_rate(baud))
      p.fail("baud", "must be a standard serial rate (9600 .. 921600); the 2F-85 ships at 115200");
    if (slave_id < 1 || slave_id > 247) p.fail("slave_id", "must be in [1, 247]");
    if (!(reply_timeout_s_ > 0.0 && reply_timeout_s_ < 10.0))
      p.fail("reply_timeout_s", "must be in (0, 10) s");
    if (max_missed < 1) p.fail("max_missed_replies", "must be at least 1");
    if (!(poll_rate_hz_ > 0.0 && poll_rate_hz_ <= 500.0))
      p.fail("poll_rate_hz", "must be in (0, 500]");
    if (!(command_timeout_s_ > 0.0)) p.fail("command_timeout_s", "must be positive");
    if (!(activation_timeout_s_ > 0.0)) p.fail("activation_timeout_s", "must be positive");
    if (closed < 1 || closed > 255) p.fail("closed_position", "must be in [1, 255]");
    if (!(max_speed_mps_ >= rq::kMinSpeedMps && max_speed_mps_ <= rq::kMaxSpeedMps))
      p.fail("max_speed_mps", "must be in [0.02, 0.15] m/s");
    if (!(width_speed_mps_ >= rq::kMinSpeedMps && width_speed_mps_ <= max_speed_mps_))
      p.fail("width_speed_mps", "must be in [0.02 m/s, max_speed_mps]");
    if (!(max_force_n_ >= rq::kMinForceN && max_force_n_ <= rq::kMaxForceN))
      p.fail("max_force_n", "must be in [20, 235] N");
    if (!(grip_force_n_ >= rq::kMinForceN && grip_force_n_ <= max_force_n_))
      p.fail("grip_force_n", "must be in [20 N, max_force_n]");
    max_missed_ = static_cast<int>(max_missed);
    closed_position_ = static_cast<int>(closed);
    ggtwin::GripperGeometry pads = k2F85Geometry;
    if (const auto spec_path = p.get_path_opt(
            "description", "the gripper spec whose pads the planners use; none: the 2F-85's")) {
      try {
        pads = ggtwin::load_gripper_spec(*spec_path).pad;
      } catch (const ggtwin::InputError& e) {
        p.fail("description", e.what());
      }
    }
    hand_ = ggtwin::read_finger_shape(p, pads);
    hand_.max_opening_m = rq::kStrokeM;
    hand_.grip_force_n = grip_force_n_;
    hand_.max_force_n = max_force_n_;
    hand_.max_speed_mps = max_speed_mps_;
    velocity_.set_timeout(command_timeout_s_);
    if (p.describing()) return;  // describe mode: the port is not opened
    if (device_.empty()) p.fail("device", "must name a serial port");

    open_port(p, static_cast<int>(baud), static_cast<int>(slave_id));
    const std::string failure = activate_gripper();
    if (!failure.empty()) {
      close();
      p.fail("device", failure);
    }
    thread_.start(poll_rate_hz_, [this] { tick(); });
  }

  // Stops motion: the fingers are told to stay where they are. Fingers stopped on an
  // object keep their request: asking for the contact position would loosen the grip.
  void deactivate() override { stop_motion(); }
  void cleanup() override { close(); }

  [[nodiscard]] ggtwin::GripperState state() const override {
    std::lock_guard lock(state_mutex_);
    throw_if_failed();
    ggtwin::GripperState g;
    g.max_width_m = rq::kStrokeM;
    g.width_m = rq::width_for_position(status_.position, closed_position_);
    g.in_contact = status_.object == rq::kContactOpening || status_.object == rq::kContactClosing;
    g.grip_force_n = 0.0;  // not measured: gCU is motor current, not the force on the pads
    return g;
  }
  [[nodiscard]] ggtwin::GripperGeometry geometry() const override { return hand_; }

  // Emulated: a position request for an end stop at the speed nearest |rate| the gripper
  // can move (none below 10 mm/s: holding is nearer than its slowest 20 mm/s).
  void command_velocity(double width_rate_mps) override {
    std::lock_guard lock(state_mutex_);
    throw_if_failed();
    double rate = std::isfinite(width_rate_mps) ? width_rate_mps : 0.0;
    if (std::abs(rate) < 0.5 * rq::kMinSpeedMps) rate = 0.0;
    rate = std::clamp(rate, -max_speed_mps_, max_speed_mps_);
    if (mode_ != Mode::velocity) hold_.reset();
    mode_ = Mode::velocity;
    velocity_.set(rate);
  }
  // Not watched for staleness: a width is a set-point the gripper keeps (a held grasp).
  void command_width(double width_m, double force_limit_n) override {
    std::lock_guard lock(state_mutex_);
    throw_if_failed();
    mode_ = Mode::target;
    hold_.reset();
    if (!std::isfinite(width_m)) {
      target_ = hold_request();
      return;
    }
    const double force_n = std::isnan(force_limit_n) ? grip_force_n_ : force_limit_n;
    target_ = rq::go_to_request(rq::position_for_width(width_m, closed_position_),
                                rq::speed_byte(width_speed_mps_),
                                rq::force_byte(std::min(force_n, max_force_n_)));
  }

 private:
  enum class Mode { idle, target, velocity };

  void open_port(const ggtwin::Params& p, int baud, int slave_id) {
    ctx_ = modbus_new_rtu(device_.c_str(), baud, 'N', 8, 1);
    if (ctx_ == nullptr)
      p.fail("device", "libmodbus refused '" + device_ + "': " + modbus_strerror(errno));
    modbus_set_slave(ctx_, slave_id);
    const auto us = static_cast<std::uint32_t>(std::lround(reply_timeout_s_ * 1e6));
    modbus_set_response_timeout(ctx_, us / 1000000, us % 1000000);
    modbus_set_byte_timeout(ctx_, us / 1000000, us % 1000000);
    if (modbus_connect(ctx_) == -1) {
      const std::string why = modbus_strerror(errno);
      modbus_free(ctx_);
      ctx_ = nullptr;
      p.fail("device", "cannot open '" + device_ + "': " + why);
    }
    where_ =
        device_ + " (unit " + std::to_string(slave_id) + ", " + std::to_string(baud) + " baud)";
  }

  // One function-04 read of the status block; false on a lost or bad reply.
  bool read_status(rq::Status* out) {
    rq::Registers regs{};
    if (modbus_read_input_registers(ctx_, rq::kStatusAddress, rq::kRegisterCount, regs.data()) !=
        rq::kRegisterCount) {
      last_io_error_ = modbus_strerror(errno);
      modbus_flush(ctx_);  // a late reply must not be taken for the next one's
      return false;
    }
    *out = rq::decode_status(regs);
    return true;
  }
  bool write_request(const rq::Request& r) {
    const rq::Registers regs = rq::encode_request(r);
    if (modbus_write_registers(ctx_, rq::kRequestAddress, rq::kRegisterCount, regs.data()) !=
        rq::kRegisterCount) {
      last_io_error_ = modbus_strerror(errno);
      modbus_flush(ctx_);
      return false;
    }
    return true;
  }

  // The manual's sequence: clear rACT, wait for the reset, set rACT, wait for gSTA 3.
  // Runs before the thread starts. The failure's text, empty on success.
  std::string activate_gripper() {
    const auto deadline = Clock::now() + std::chrono::duration<double>(activation_timeout_s_);
    const auto period = std::chrono::duration<double>(1.0 / poll_rate_hz_);
    enum class Step { reset, wait_reset, activate, wait_active } step = Step::reset;
    rq::Request activate;
    activate.activate = true;
    bool heard = false;
    rq::Status s;
    while (Clock::now() < deadline) {
      switch (step) {
        case Step::reset:
          if (write_request(rq::Request{})) {
            heard = true;
            step = Step::wait_reset;
          }
          break;
        case Step::wait_reset:
          if (read_status(&s) && !s.activated && s.activation == 0) step = Step::activate;
          break;
        case Step::activate:
          if (write_request(activate)) step = Step::wait_active;
          break;
        case Step::wait_active:
          if (!read_status(&s)) break;
          // 0x05 and 0x07 say activation is still under way, not that it failed.
          if (!rq::fault_is_benign(s.fault) && s.fault != 0x05 && s.fault != 0x07)
            return "the Robotiq 2F-85 on " + where_ + " reports " + rq::describe_fault(s) +
                   " while activating";
          if (s.activated && s.activation == rq::kActivationComplete) {
            status_ = s;
            return {};
          }
          break;
      }
      std::this_thread::sleep_for(period);
    }
    if (!heard)
      return "no reply from the Robotiq 2F-85 on " + where_ + " within activation_timeout_s (" +
             seconds_text(activation_timeout_s_) + "): " + last_io_error_;
    return "the Robotiq 2F-85 on " + where_ + " did not finish activating within " +
           seconds_text(activation_timeout_s_) + " (gSTA " + std::to_string(s.activation) +
           ", gACT " + std::to_string(s.activated ? 1 : 0) + ")";
  }

  // Called with state_mutex_ held.
  void throw_if_failed() const {
    if (ctx_ == nullptr) throw std::runtime_error("robotiq_2f85: not configured");
    if (!error_.empty()) throw std::runtime_error(error_);
    const std::string e = thread_.error();
    if (!e.empty()) throw std::runtime_error("robotiq_2f85: " + e);
  }

  // The current request with the fingers asked to stay at the last position read.
  // Called with state_mutex_ held.
  [[nodiscard]] rq::Request hold_request() const {
    rq::Request r = sent_.value_or(
        rq::go_to_request(0, rq::speed_byte(width_speed_mps_), rq::force_byte(grip_force_n_)));
    r.activate = true;
    r.go_to = true;
    r.position = status_.position;
    return r;
  }

  // What the gripper should be told now; none before the first command. Called with
  // state_mutex_ held.
  std::optional<rq::Request> wanted() {
    switch (mode_) {
      case Mode::idle:
        return std::nullopt;
      case Mode::target:
        return target_;
      case Mode::velocity: {
        const double rate = velocity_.get();  // 0 once stale
        if (rate == 0.0) {
          if (!hold_) hold_ = hold_request();  // where the fingers were when it stopped
          return hold_;
        }
        hold_.reset();
        const auto end_stop = static_cast<std::uint8_t>(rate > 0.0 ? 0 : closed_position_);
        return rq::go_to_request(end_stop, rq::speed_byte(std::abs(rate)),
                                 rq::force_byte(grip_force_n_));
      }
    }
    return std::nullopt;
  }

  // Called with state_mutex_ held, on a status just read.
  void check_status(const rq::Status& s) {
    if (!rq::fault_is_benign(s.fault)) {
      error_ = "robotiq_2f85: " + rq::describe_fault(s) + " on " + device_;
    } else if (!s.activated || s.activation != rq::kActivationComplete) {
      error_ = "robotiq_2f85: the gripper on " + device_ + " is no longer activated (gSTA " +
               std::to_string(s.activation) + ")";
    }
  }

  void tick() {
    std::lock_guard bus(bus_mutex_);
    rq::Status s;
    const bool got = read_status(&s);
    std::optional<rq::Request> send;
    {
      std::lock_guard lock(state_mutex_);
      if (got) {
        missed_polls_ = 0;
        status_ = s;
        if (error_.empty()) {
          check_status(s);
          // A fault seen in a fresh status: hold there, once. After lost replies nothing
          // is sent, since the last position known may be far from where the fingers are.
          if (!error_.empty()) send = hold_request();
        }
      } else if (++missed_polls_ >= max_missed_ && error_.empty()) {
        error_ = "robotiq_2f85: no reply from " + device_ + " for " +
                 std::to_string(missed_polls_) + " polls (" + last_io_error_ + ")";
      }
      if (error_.empty()) {
        send = wanted();
        if (send && sent_ && *send == *sent_) send.reset();  // unchanged: nothing to say
      }
    }
    if (!send) return;
    const bool ok = write_request(*send);
    std::lock_guard lock(state_mutex_);
    if (ok) {
      sent_ = *send;
      failed_writes_ = 0;
    } else if (++failed_writes_ >= max_missed_ && error_.empty()) {
      error_ = "robotiq_2f85: no reply from " + device_ + " to " + std::to_string(failed_writes_) +
               " requests in a row (" + last_io_error_ + ")";
    }
  }

  void stop_motion() {
    if (ctx_ == nullptr) return;
    std::lock_guard bus(bus_mutex_);  // no tick in flight: its request cannot follow ours
    rq::Request hold;
    {
      std::lock_guard lock(state_mutex_);
      velocity_.reset();
      const bool on_object =
          status_.object == rq::kContactOpening || status_.object == rq::kContactClosing;
      if (!error_.empty() || mode_ == Mode::idle) {
        mode_ = Mode::idle;
        return;
      }
      if (on_object && sent_ && wanted() == sent_) {
        mode_ = Mode::target;
        target_ = *sent_;
        return;
      }
      hold = hold_request();
      mode_ = Mode::target;
      target_ = hold;
      hold_.reset();
    }
    if (write_request(hold)) {
      std::lock_guard lock(state_mutex_);
      sent_ = hold;
    }  // else the next tick sends it
  }

  void close() noexcept {
    thread_.stop();
    if (ctx_ == nullptr) return;
    try {
      stop_motion();
    } catch (...) {  // best effort on the way out
    }
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
  }

  std::string device_;
  std::string where_;  // the device with its unit id and rate, for messages
  double reply_timeout_s_ = 0.1;
  int max_missed_ = 3;
  double poll_rate_hz_ = 50.0;
  double command_timeout_s_ = 0.2;
  double activation_timeout_s_ = 5.0;
  int closed_position_ = 230;
  double max_speed_mps_ = rq::kMaxSpeedMps;
  double width_speed_mps_ = 0.1;
  double max_force_n_ = rq::kMaxForceN;
  double grip_force_n_ = rq::kMinForceN;
  ggtwin::GripperGeometry hand_ = k2F85Geometry;

  modbus_t* ctx_ = nullptr;
  std::mutex bus_mutex_;       // one transaction at a time on ctx_
  std::string last_io_error_;  // under bus_mutex_ (or before the thread runs)

  mutable std::mutex state_mutex_;
  rq::Status status_;  // the last status read
  std::string error_;  // why the run ends; latched
  int missed_polls_ = 0;
  int failed_writes_ = 0;
  Mode mode_ = Mode::idle;
  rq::Request target_;                                   // Mode::target
  ggtwin::hw::FreshCommand<double> velocity_{0.0, 0.2};  // Mode::velocity; 0 holds
  std::optional<rq::Request> hold_;                      // Mode::velocity, once stopped or stale
  std::optional<rq::Request> sent_;  // the last request the gripper acknowledged

  ggtwin::hw::PeriodicThread thread_;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(Robotiq2F85, "robotiq_2f85", "gripper",
                       "Robotiq 2F-85 adaptive gripper over Modbus RTU (libmodbus)")
