// A real single-node Slurm for tests, from Debian's packages: munged, slurmctld and
// slurmd on loopback ports with a generated slurm.conf in a scratch folder, every
// daemon started here and stopped (with its jobs) on destruction. Clients (sbatch,
// squeue, scancel) find it through SLURM_CONF, set for this process and its children.
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace ggtwin::test {

inline bool have_program(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

// A TCP port nothing listens on now.
inline int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  close(fd);
  return port;
}

// Runs a shell command, returning its output (stdout and stderr).
inline std::string shell_output(const std::string& cmd, int* exit_code = nullptr) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  if (exit_code != nullptr) *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

class SlurmCluster {
 public:
  static bool available() {
    return have_program("/usr/sbin/munged") && have_program("/usr/sbin/slurmctld") &&
           have_program("/usr/sbin/slurmd") && have_program("/usr/bin/sbatch");
  }

  // Starts the daemons; `error()` says why where they did not come up.
  SlurmCluster(const std::filesystem::path& dir, int max_array_size) : dir_(dir) {
    namespace fs = std::filesystem;
    fs::create_directories(dir / "state");
    fs::create_directories(dir / "spool");
    const fs::path key = dir / "munge.key";
    {
      std::ofstream k(key, std::ios::binary);
      std::mt19937 rng(12345);
      for (int i = 0; i < 1024; ++i) k.put(static_cast<char>(rng() & 0xff));
    }
    chmod(key.c_str(), 0400);
    const fs::path sock = dir / "munge.socket";
    start({"/usr/sbin/munged", "--foreground", "--force", "--socket=" + sock.string(),
           "--key-file=" + key.string(), "--pid-file=" + (dir / "munged.pid").string(),
           "--log-file=" + (dir / "munged.log").string(),
           "--seed-file=" + (dir / "munged.seed").string()},
          dir / "munged.out");
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const fs::path conf = dir / "slurm.conf";
    std::ofstream(conf)
        << "ClusterName=ggtwintest\nSlurmctldHost=" << host << "(127.0.0.1)\n"
        << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
        << "SlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\nCredType=cred/munge\n"
        << "AuthInfo=socket=" << sock.string() << "\n"
        << "StateSaveLocation=" << (dir / "state").string() << "\n"
        << "SlurmdSpoolDir=" << (dir / "spool").string() << "\n"
        << "SlurmctldPidFile=" << (dir / "slurmctld.pid").string() << "\n"
        << "SlurmdPidFile=" << (dir / "slurmd.pid").string() << "\n"
        << "SlurmctldLogFile=" << (dir / "slurmctld.log").string() << "\n"
        << "SlurmdLogFile=" << (dir / "slurmd.log").string() << "\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSwitchType=switch/none\n"
        << "MpiDefault=none\nReturnToService=2\nSchedulerType=sched/backfill\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
        << "JobCompType=jobcomp/none\nAccountingStorageType=accounting_storage/none\n"
        << "JobAcctGatherType=jobacct_gather/none\nMaxArraySize=" << max_array_size << "\n"
        << "SchedulerParameters=sched_interval=1\nMinJobAge=300\n"
        << "NodeName=ggtwin0 NodeHostname=" << host << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
        << "PartitionName=test Nodes=ggtwin0 Default=YES MaxTime=INFINITE State=UP\n";
    setenv("SLURM_CONF", conf.c_str(), 1);
    wait_for([&] { return std::filesystem::exists(sock); }, 10);
    start({"/usr/sbin/slurmctld", "-D", "-i", "-f", conf.string()}, dir / "slurmctld.out");
    start({"/usr/sbin/slurmd", "-D", "-f", conf.string(), "-N", "ggtwin0"}, dir / "slurmd.out");
    const bool idle = wait_for(
        [] {
          const std::string s = shell_output("sinfo -h -o %T");
          return s.find("idle") != std::string::npos;
        },
        60);
    if (!idle)
      error_ = "the node did not come up: sinfo says '" + shell_output("sinfo -h -o %T") +
               "'; see " + dir.string();
  }
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  ~SlurmCluster() {
    shell_output("scancel --full -u root");
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      kill(*it, SIGTERM);
      bool gone = false;
      for (int i = 0; i < 100 && !gone; ++i) {
        gone = waitpid(*it, nullptr, WNOHANG) == *it;
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (!gone) {
        kill(*it, SIGKILL);
        waitpid(*it, nullptr, 0);
      }
    }
    unsetenv("SLURM_CONF");
  }
  [[nodiscard]] const std::string& error() const { return error_; }

  // Polls `done` every 100 ms for up to `seconds`.
  template <class F>
  static bool wait_for(F done, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return done();
  }

 private:
  void start(const std::vector<std::string>& argv, const std::filesystem::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
      if (freopen(log.c_str(), "w", stdout) == nullptr) _exit(127);
      if (freopen(log.c_str(), "a", stderr) == nullptr) _exit(127);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
  std::filesystem::path dir_;
  std::vector<pid_t> pids_;
  std::string error_;
};

}  // namespace ggtwin::test
