// A real ROS graph for the tests: rosmaster on a free loopback port, child processes
// (stand-in nodes, the ggtwin CLI) that are always killed, and the test process itself
// joined as a node. ROS_MASTER_URI and ROS_IP=127.0.0.1 are set for everyone.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ggtwin::test {

inline int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    close(fd);
    throw std::runtime_error("no free loopback port");
  }
  close(fd);
  return ntohs(addr.sin_port);
}

inline bool port_open(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
  close(fd);
  return ok;
}

// A child process with stdout+stderr in a log file; SIGTERM then SIGKILL on destruction.
class Child {
 public:
  // `env` entries ("NAME=value") override the test process's environment.
  Child(std::vector<std::string> argv, const std::filesystem::path& log,
        const std::vector<std::string>& env = {})
      : log_(log) {
    std::vector<std::string> env_strings = env;
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry = *e;
      bool overridden = false;
      for (const auto& o : env)
        overridden =
            overridden || entry.substr(0, entry.find('=') + 1) == o.substr(0, o.find('=') + 1);
      if (!overridden) env_strings.push_back(entry);
    }
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    const int rc = posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() { terminate(); }

  // Exit code once it has ended (-1 for a signal), or nullopt while running.
  std::optional<int> poll() {
    if (pid_ <= 0) return status_;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      pid_ = -1;
    }
    return status_;
  }
  // Waits up to timeout_s for the exit code; kills and returns nullopt past it.
  std::optional<int> wait(double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (auto s = poll()) return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    terminate();
    return std::nullopt;
  }
  void terminate() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 100 && !poll(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  [[nodiscard]] std::string output() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::filesystem::path log_;
};

template <class F>
bool eventually(F done, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

// One logged velocity message of the stand-in driver.
struct LoggedTwist {
  double wall_s = 0.0;
  double v[6] = {0, 0, 0, 0, 0, 0};
  [[nodiscard]] bool zero() const {
    for (double x : v)
      if (x != 0.0) return false;
    return true;
  }
};

inline std::vector<LoggedTwist> read_twist_log(const std::filesystem::path& file) {
  std::vector<LoggedTwist> out;
  std::ifstream in(file);
  LoggedTwist t;
  while (in >> t.wall_s >> t.v[0] >> t.v[1] >> t.v[2] >> t.v[3] >> t.v[4] >> t.v[5]) {
    out.push_back(t);
  }
  return out;
}

inline double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace ggtwin::test
