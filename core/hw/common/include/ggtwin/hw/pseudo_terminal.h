// A pseudo-terminal pair for a stand-in serial device: the client (the driver under
// test) opens device() as it would /dev/ttyUSB0, the stand-in reads and writes
// master_fd(). The slave side is raw from the start (nothing echoed or translated
// before the client sets the line up) and held open, so the master never reads EIO
// between one client closing and the next opening.
#pragma once

#include <string>

namespace ggtwin::hw {

class PseudoTerminal {
 public:
  // Throws std::runtime_error naming the call that failed.
  PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal();

  // The slave side's path, e.g. /dev/pts/3.
  [[nodiscard]] const std::string& device() const { return device_; }
  [[nodiscard]] int master_fd() const { return master_fd_; }

 private:
  std::string device_;
  int master_fd_ = -1;
  int slave_fd_ = -1;
};

}  // namespace ggtwin::hw
