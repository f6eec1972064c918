// A stand-in for a Modbus RTU device, for testing a driver without the hardware: it
// serves a register map on a pseudo-terminal through libmodbus's server side, so the
// driver opens device() as it would /dev/ttyUSB0 and speaks real RTU frames (CRC,
// unit id, timing). A subclass gives the device its behaviour through the hooks, which
// run on the serving thread with mutex() held; the cues lose replies or go silent, as a
// loose cable or a powered-off device does.
#pragma once

#include <modbus.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "ggtwin/hw/pseudo_terminal.h"

namespace ggtwin::hw {

struct ModbusRtuMapLayout {
  int slave_id = 1;
  int holding_start = 0, holding_count = 0;  // functions 03, 06, 16
  int input_start = 0, input_count = 0;      // function 04
  int poll_us = 10000;                       // how often on_poll runs with no request
};

class ModbusRtuStandIn {
 public:
  explicit ModbusRtuStandIn(const ModbusRtuMapLayout& layout);
  ModbusRtuStandIn(const ModbusRtuStandIn&) = delete;
  ModbusRtuStandIn& operator=(const ModbusRtuStandIn&) = delete;
  virtual ~ModbusRtuStandIn();

  [[nodiscard]] const std::string& device() const { return pty_.device(); }

  // The next n requests are lost: neither acted on nor answered.
  void drop_replies(int n);
  // Answers nothing from now on (true) or again (false).
  void set_silent(bool silent);
  // Requests left unanswered on cue so far.
  [[nodiscard]] long dropped() const;

 protected:
  // Starts serving: call at the end of the subclass's constructor, once its hooks can run.
  void start();
  // Stops serving and joins: call first in the subclass's destructor.
  void stop();
  // Hooks, on the serving thread with mutex() held. on_poll: every wake-up, before any
  // request is answered (advance the device's state to now). before_reply: a request
  // about to be answered from the map (publish the status it should read).
  // after_reply: a request answered (act on what was written).
  virtual void on_poll() {}
  virtual void before_reply(const std::uint8_t* /*request*/, int /*length*/) {}
  virtual void after_reply(const std::uint8_t* /*request*/, int /*length*/) {}

  [[nodiscard]] std::mutex& mutex() const { return mutex_; }
  // The register map; with mutex() held.
  [[nodiscard]] modbus_mapping_t& map() { return *map_; }

 private:
  void serve();
  void answer(const std::uint8_t* request, int length);

  PseudoTerminal pty_;
  modbus_t* ctx_ = nullptr;
  modbus_mapping_t* map_ = nullptr;
  mutable std::mutex mutex_;
  int drop_ = 0;
  long dropped_ = 0;
  bool silent_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ggtwin::hw
