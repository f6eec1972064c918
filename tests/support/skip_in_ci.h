// Skipping a test for want of something this machine lacks. Outside CI a skip is a
// skip, with its reason. In CI (CI set, not "false" or "0"), .ci/run has installed every
// tool the tests use, so a missing tool fails the test; missing shared data fails it
// too where the shared data folder is there (then a piece of it is missing), and skips
// only where there is no shared data folder at all.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "ggtwin/shared_data.h"

namespace ggtwin_test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return false;
  const std::string v(ci);
  return !v.empty() && v != "false" && v != "0";
}

inline bool shared_data_folder_present() {
  std::error_code ec;
  return std::filesystem::is_directory(ggtwin::shared_data_dir(), ec);
}

}  // namespace ggtwin_test

// Skips the test, or fails it when `must_run`; `message` is a stream expression.
#define GGTWIN_SKIP_OR_FAIL(must_run, message)                       \
  do {                                                               \
    std::ostringstream ggtwin_why_;                                  \
    ggtwin_why_ << message;                                          \
    if (must_run) {                                                  \
      FAIL() << ggtwin_why_.str() << " (a skip is a failure in CI)"; \
    }                                                                \
    GTEST_SKIP() << ggtwin_why_.str();                               \
  } while (0)

// A tool scripts/setup-debian.sh installs (EGL, Slurm, Chromium) is missing.
#define GGTWIN_SKIP_MISSING_TOOL(message) GGTWIN_SKIP_OR_FAIL(::ggtwin_test::in_ci(), message)

// A file of the shared data (GGTWIN_SHARED_DATA) is missing.
#define GGTWIN_SKIP_MISSING_DATA(message)                                                    \
  GGTWIN_SKIP_OR_FAIL(::ggtwin_test::in_ci() && ::ggtwin_test::shared_data_folder_present(), \
                      message)
