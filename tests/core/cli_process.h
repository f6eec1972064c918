// Runs the ggtwin executable (or any command) as a child process and captures what it
// printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "test_paths.h"

namespace ggtwin::test {

struct ProcessResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdout and stderr together.
inline ProcessResult run_command(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  ProcessResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  // A signal (segfault, abort) leaves exit_code at -1 so tests see it as a crash.
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline ProcessResult run_ggtwin(const std::string& args) {
  return run_command(ggtwin_exe().string() + " " + args);
}

}  // namespace ggtwin::test
