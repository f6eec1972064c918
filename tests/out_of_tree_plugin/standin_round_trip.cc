// A driver's test as a user would build one out of tree: a stand-in Modbus RTU device
// (ggtwin::hw_standin) on a pseudo-terminal, a libmodbus client writing and reading its
// registers through the pty, and the driver's command thread (ggtwin::hw_common)
// polling it. Exit 0 when the register written comes back and the thread ticked.
#include <modbus.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "ggtwin/hw/modbus_rtu_standin.h"
#include "ggtwin/hw/periodic_thread.h"

namespace {

// Holding registers 100-101: a set-point and its echo, which follows one poll later.
class EchoDevice final : public ggtwin::hw::ModbusRtuStandIn {
 public:
  EchoDevice() : ModbusRtuStandIn({.slave_id = 3, .holding_start = 100, .holding_count = 2}) {
    start();
  }
  ~EchoDevice() override { stop(); }

 private:
  void on_poll() override { map().tab_registers[1] = map().tab_registers[0]; }
};

}  // namespace

int main() {
  EchoDevice device;
  modbus_t* client = modbus_new_rtu(device.device().c_str(), 115200, 'N', 8, 1);
  if (client == nullptr || modbus_set_slave(client, 3) != 0 || modbus_connect(client) != 0) {
    std::fprintf(stderr, "cannot open %s\n", device.device().c_str());
    return 1;
  }
  ggtwin::hw::PeriodicThread poll;
  std::uint16_t echo = 0;
  int ok = 0;
  poll.start(50.0, [&] {
    std::uint16_t r[2];
    if (modbus_read_registers(client, 100, 2, r) == 2) {
      echo = r[1];
      ++ok;
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  poll.stop();
  if (modbus_write_register(client, 100, 1234) != 1) return 1;
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  poll.start(50.0, [&] {
    std::uint16_t r[2];
    if (modbus_read_registers(client, 100, 2, r) == 2) echo = r[1];
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  poll.stop();
  modbus_close(client);
  modbus_free(client);
  std::printf("polls answered %d, echo %u\n", ok, static_cast<unsigned>(echo));
  return ok > 0 && echo == 1234 ? 0 : 1;
}
