#include "ggtwin/hw/pseudo_terminal.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ggtwin::hw {

PseudoTerminal::PseudoTerminal() {
  const auto fail = [this](const std::string& what) {
    const std::string why = std::strerror(errno);
    if (slave_fd_ >= 0) ::close(slave_fd_);
    if (master_fd_ >= 0) ::close(master_fd_);
    throw std::runtime_error("pseudo-terminal: " + what + ": " + why);
  };
  master_fd_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_fd_ < 0) fail("posix_openpt");
  char name[128];
  if (grantpt(master_fd_) != 0 || unlockpt(master_fd_) != 0 ||
      ptsname_r(master_fd_, name, sizeof name) != 0)
    fail("grantpt/unlockpt/ptsname");
  device_ = name;
  slave_fd_ = ::open(name, O_RDWR | O_NOCTTY);
  if (slave_fd_ < 0) fail("opening " + device_);
  termios tio{};
  if (tcgetattr(slave_fd_, &tio) != 0) fail("tcgetattr on " + device_);
  cfmakeraw(&tio);
  if (tcsetattr(slave_fd_, TCSANOW, &tio) != 0) fail("tcsetattr on " + device_);
}

PseudoTerminal::~PseudoTerminal() {
  ::close(slave_fd_);
  ::close(master_fd_);
}

}  // namespace ggtwin::hw
