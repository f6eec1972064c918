// Real plugins in the test's process (support/plugin_under_test.h), and scoped
// environment variables for the stand-in libraries' fault switches.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "support/plugin_under_test.h"

namespace ggtwin::test {

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    setenv(name, value.c_str(), 1);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

}  // namespace ggtwin::test
