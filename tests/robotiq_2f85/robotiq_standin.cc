#include "robotiq_standin.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ggtwin::test {
namespace {

// The published map (2F-85 & 2F-140 manual, "Gripper Register Mapping").
constexpr int kRequestAddress = 0x03E8;
constexpr int kStatusAddress = 0x07D0;
constexpr int kBlock = 3;            // registers per block
constexpr std::uint8_t kAct = 0x01;  // rACT / gACT
constexpr std::uint8_t kGto = 0x08;  // rGTO / gGTO

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int RobotiqStandInState::reported_position() const {
  return static_cast<int>(std::clamp(std::lround(position), 0L, 255L));
}

// Holding registers from 0x03E8 through the status block, so that function 03 reads
// the status as function 04 does (the status is copied into both before each reply).
RobotiqStandIn::RobotiqStandIn(RobotiqStandInOptions options)
    : hw::ModbusRtuStandIn({.slave_id = options.slave_id,
                            .holding_start = kRequestAddress,
                            .holding_count = kStatusAddress + kBlock - kRequestAddress,
                            .input_start = kStatusAddress,
                            .input_count = kBlock}),
      options_(options) {
  state_.position = options_.initial_position;
  last_step_s_ = now_s();
  publish_status();
  start();
}

RobotiqStandIn::~RobotiqStandIn() { stop(); }

void RobotiqStandIn::set_fault(std::uint8_t code) {
  std::lock_guard lock(mutex());
  injected_fault_ = code;
}
void RobotiqStandIn::set_object_at(std::optional<double> position) {
  std::lock_guard lock(mutex());
  object_at_ = position;
}

RobotiqStandInState RobotiqStandIn::state() const {
  RobotiqStandInState s;
  {
    std::lock_guard lock(mutex());
    s = state_;
  }
  s.dropped = dropped();
  return s;
}

std::vector<std::vector<std::uint8_t>> RobotiqStandIn::write_frames() const {
  std::lock_guard lock(mutex());
  return write_frames_;
}

void RobotiqStandIn::before_reply(const std::uint8_t* req, int length) {
  if (req[1] == 0x10) write_frames_.emplace_back(req, req + length);
  publish_status();
}

void RobotiqStandIn::after_reply(const std::uint8_t* req, int /*length*/) {
  const std::uint8_t function = req[1];
  const int address = (req[2] << 8) | req[3];
  if (function == 0x10 && address == kRequestAddress) {
    ++state_.writes;
    take_request();
  } else if (function == 0x03 || function == 0x04) {
    ++state_.reads;
  }
}

void RobotiqStandIn::take_request() {
  const std::uint16_t* r = map().tab_registers;  // index 0 is 0x03E8
  state_.action = static_cast<std::uint8_t>(r[0] >> 8);
  state_.position_request = static_cast<std::uint8_t>(r[1] & 0xFF);
  state_.speed = static_cast<std::uint8_t>(r[2] >> 8);
  state_.force = static_cast<std::uint8_t>(r[2] & 0xFF);
  const bool act = (state_.action & kAct) != 0;
  if (!act) {
    state_.activation = 0;  // reset
  } else if (!activation_requested_) {
    state_.activation = 1;  // a rising edge of rACT starts activation
    activation_started_s_ = now_s();
  }
  activation_requested_ = act;
}

void RobotiqStandIn::step() {
  const double t = now_s();
  const double dt = t - last_step_s_;
  last_step_s_ = t;
  if (state_.activation == 1 && t - activation_started_s_ >= options_.activation_s)
    state_.activation = 3;
  const bool act = (state_.action & kAct) != 0;
  const bool go = (state_.action & kGto) != 0;
  // The priority faults the manual lists for a move asked too early, unless one is injected.
  state_.fault = injected_fault_ != 0           ? injected_fault_
                 : go && !act                   ? std::uint8_t{0x07}
                 : go && state_.activation != 3 ? std::uint8_t{0x05}
                                                : std::uint8_t{0};
  if (!go || !act || state_.activation != 3 || injected_fault_ >= 0x0A) {
    state_.object = 0;
    return;
  }
  const double target =
      std::clamp(static_cast<double>(state_.position_request), 0.0, options_.closed_limit);
  const double mm_per_s = 20.0 + 130.0 * state_.speed / 255.0;
  const double travel = mm_per_s * options_.closed_limit / options_.stroke_mm * dt;
  double& x = state_.position;
  if (target > x && object_at_ && *object_at_ >= x - 1e-9 && *object_at_ < target &&
      x + travel >= *object_at_) {
    x = *object_at_;
    state_.object = 2;  // stopped by contact while closing
  } else if (std::abs(target - x) <= travel) {
    x = target;
    state_.object = 3;  // at the requested position
  } else {
    x += target > x ? travel : -travel;
    state_.object = 0;  // moving
  }
}

void RobotiqStandIn::publish_status() {
  const auto gripper =
      static_cast<std::uint8_t>((state_.action & kAct) | (state_.action & kGto) |
                                ((state_.activation & 0x3) << 4) | ((state_.object & 0x3) << 6));
  const int position = state_.reported_position();
  const bool moving = state_.object == 0 && (state_.action & kGto) != 0;
  const int current = state_.object == 2 ? 10 + state_.force / 4 : moving ? 8 : 0;
  const std::uint16_t regs[kBlock] = {
      static_cast<std::uint16_t>(gripper << 8),
      static_cast<std::uint16_t>((state_.fault << 8) | state_.position_request),
      static_cast<std::uint16_t>((position << 8) | current)};
  for (int i = 0; i < kBlock; ++i) {
    map().tab_input_registers[i] = regs[i];
    map().tab_registers[kStatusAddress - kRequestAddress + i] = regs[i];
  }
}

}  // namespace ggtwin::test
