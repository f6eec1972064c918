// Error types that decide the process exit code: InputError (bad input or
// configuration) exits 2, anything else 1. Messages are one line.
#pragma once

#include <stdexcept>
#include <string>

namespace ggtwin {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~InputError() override;
};

// A scenario or parameter problem, located in its source file.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
  ~ConfigError() override;
};

// A plugin library that cannot be loaded or does not speak this ABI.
class PluginError : public InputError {
 public:
  using InputError::InputError;
  ~PluginError() override;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace ggtwin
