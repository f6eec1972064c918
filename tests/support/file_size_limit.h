// Runs a piece of a test in a child process whose files cannot grow past `limit_bytes`
// (RLIMIT_FSIZE, with SIGXFSZ ignored so a write past it fails with EFBIG): the same
// failure a full disk gives a writer, without needing a full disk. The child's return
// value (0 = every check held) becomes its exit status; what it prints goes to stderr.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

namespace ggtwin_test {

inline int run_with_file_size_limit(rlim_t limit_bytes, const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{limit_bytes, limit_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(100);
    int rc = 101;
    try {
      rc = body();
    } catch (...) {
      rc = 102;  // the body is meant to catch what it expects
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace ggtwin_test
