// A stand-in Robotiq 2F-85 on a pseudo-terminal (ggtwin::hw::ModbusRtuStandIn): it
// serves the gripper's published register map (request block at 0x03E8, function 16;
// status block at 0x07D0, functions 04 and 03) as Modbus RTU, so a client opens
// device() as it would /dev/ttyUSB0. Behind it, a simple gripper: activation takes
// activation_s (gSTA 0 -> 1 -> 3), the fingers move toward rPR at the speed rSP asks for
// and stop on an object placed at a position count. The register bits are decoded here
// from the manual's map on their own, not with the plugin's codec, so that a mistake
// in one does not hide in the other. Faults on cue: lost replies, a gFLT code, silence.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/hw/modbus_rtu_standin.h"

namespace ggtwin::test {

struct RobotiqStandInOptions {
  int slave_id = 9;
  double activation_s = 0.05;   // infinity: activation never completes
  double closed_limit = 230.0;  // where closing fingers stop with nothing between them
  double initial_position = 0.0;
  double stroke_mm = 85.0;  // with closed_limit, turns rSP's mm/s into counts per second
};

// What the stand-in was last told and where its fingers are.
struct RobotiqStandInState {
  std::uint8_t action = 0;                      // request byte 0 (rACT bit 0, rGTO bit 3)
  std::uint8_t position_request = 0;            // rPR
  std::uint8_t speed = 0;                       // rSP
  std::uint8_t force = 0;                       // rFR
  double position = 0.0;                        // counts; gPO is this rounded
  int activation = 0;                           // gSTA
  int object = 0;                               // gOBJ
  std::uint8_t fault = 0;                       // gFLT as reported
  long reads = 0;                               // status reads answered (functions 03 and 04)
  long writes = 0;                              // request writes answered (function 16)
  long dropped = 0;                             // requests left unanswered on cue
  [[nodiscard]] int reported_position() const;  // gPO
};

class RobotiqStandIn final : public hw::ModbusRtuStandIn {
 public:
  explicit RobotiqStandIn(RobotiqStandInOptions options = {});
  ~RobotiqStandIn() override;

  // The gFLT code reported from now on (0: none); codes from 0x0A stop the fingers.
  void set_fault(std::uint8_t code);
  // Closing fingers stop at this position count with gOBJ 2; none: nothing to grip.
  void set_object_at(std::optional<double> position);

  [[nodiscard]] RobotiqStandInState state() const;
  // Every function-16 request frame received, in order, slave id to CRC.
  [[nodiscard]] std::vector<std::vector<std::uint8_t>> write_frames() const;

 private:
  void on_poll() override { step(); }
  void before_reply(const std::uint8_t* req, int length) override;
  void after_reply(const std::uint8_t* req, int length) override;
  void step();            // the fingers up to now
  void take_request();    // the request registers just written
  void publish_status();  // the status registers as of now

  RobotiqStandInOptions options_;
  RobotiqStandInState state_;
  bool activation_requested_ = false;
  double activation_started_s_ = 0.0;
  double last_step_s_ = 0.0;
  std::uint8_t injected_fault_ = 0;
  std::optional<double> object_at_;
  std::vector<std::vector<std::uint8_t>> write_frames_;
};

}  // namespace ggtwin::test
