#include "ggtwin/hw/modbus_rtu_standin.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace ggtwin::hw {

ModbusRtuStandIn::ModbusRtuStandIn(const ModbusRtuMapLayout& layout) {
  // The master side is the server's "socket": no modbus_connect, which would open the
  // path and set termios on the client's side of the line.
  ctx_ = modbus_new_rtu(pty_.device().c_str(), 115200, 'N', 8, 1);
  if (ctx_ == nullptr)
    throw std::runtime_error(std::string("modbus stand-in: modbus_new_rtu: ") +
                             std::strerror(errno));
  modbus_set_slave(ctx_, layout.slave_id);
  modbus_set_socket(ctx_, pty_.master_fd());
  modbus_set_indication_timeout(ctx_, 0, static_cast<std::uint32_t>(layout.poll_us));
  map_ = modbus_mapping_new_start_address(0, 0, 0, 0, layout.holding_start, layout.holding_count,
                                          layout.input_start, layout.input_count);
  if (map_ == nullptr) {
    modbus_free(ctx_);
    throw std::runtime_error(std::string("modbus stand-in: modbus_mapping_new_start_address: ") +
                             std::strerror(errno));
  }
}

ModbusRtuStandIn::~ModbusRtuStandIn() {
  stop();
  modbus_mapping_free(map_);
  modbus_free(ctx_);  // closes nothing: it never opened the line
}

void ModbusRtuStandIn::start() {
  thread_ = std::thread([this] { serve(); });
}

void ModbusRtuStandIn::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void ModbusRtuStandIn::drop_replies(int n) {
  std::lock_guard lock(mutex_);
  drop_ += n;
}
void ModbusRtuStandIn::set_silent(bool silent) {
  std::lock_guard lock(mutex_);
  silent_ = silent;
}
long ModbusRtuStandIn::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

void ModbusRtuStandIn::serve() {
  std::uint8_t request[MODBUS_RTU_MAX_ADU_LENGTH];
  while (!stop_) {
    // -1: nothing within the poll interval, or a frame with a bad CRC (libmodbus drops
    // it); 0: a request for another unit id.
    const int n = modbus_receive(ctx_, request);
    if (n < 0 && errno != ETIMEDOUT) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::lock_guard lock(mutex_);
    on_poll();
    if (n > 0) answer(request, n);
  }
}

void ModbusRtuStandIn::answer(const std::uint8_t* request, int length) {
  if (silent_) return;
  if (drop_ > 0) {
    --drop_;
    ++dropped_;
    return;
  }
  before_reply(request, length);
  if (modbus_reply(ctx_, request, length, map_) < 0) return;
  after_reply(request, length);
}

}  // namespace ggtwin::hw
