#include "campaign.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "shard_merge.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

struct Captured {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs argv (PATH searched) and returns what it printed; exit 127 where it cannot start.
Captured capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  Captured c;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    c.output.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

// Starts argv with stdout and stderr appended to `log`; returns its pid.
pid_t spawn_logged(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) _exit(127);
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fs::path shard_dir(const Json& m, int shard) {
  return fs::path(m["dir"].get<std::string>()) / "shards" / std::to_string(shard);
}

// The shard's `ggtwin run` command line; "$I" where `shard` is 0 (a Slurm script's).
std::vector<std::string> shard_command(const Json& m, int shard) {
  const int n = m["tasks"].get<int>();
  const std::string i = shard > 0 ? std::to_string(shard) : "$I";
  std::vector<std::string> a{m["ggtwin"].get<std::string>(),
                             "run",
                             m["scenario"].get<std::string>(),
                             "--shard",
                             i + "/" + std::to_string(n),
                             "--out",
                             (fs::path(m["dir"].get<std::string>()) / "shards" / i).string(),
                             "--threads",
                             std::to_string(m["threads"].get<int>())};
  if (m.contains("seed"))
    a.insert(a.end(), {"--seed", std::to_string(m["seed"].get<std::uint64_t>())});
  if (m.contains("trials"))
    a.insert(a.end(), {"--trials", std::to_string(m["trials"].get<std::int64_t>())});
  if (m.contains("objects")) a.insert(a.end(), {"--objects", m["objects"].get<std::string>()});
  return a;
}

std::vector<std::string> merge_command(const Json& m) {
  std::vector<std::string> a{m["ggtwin"].get<std::string>(), "merge",
                             (fs::path(m["dir"].get<std::string>()) / "merged").string()};
  for (int i = 1; i <= m["tasks"].get<int>(); ++i) a.push_back(shard_dir(m, i).string());
  return a;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) {
    // Every part quoted, "$I" (the shard of the array task) left to the shell.
    std::string word;
    std::size_t pos = 0;
    for (std::size_t at; (at = a.find("$I", pos)) != std::string::npos; pos = at + 2)
      word += quoted(a.substr(pos, at - pos)) + "\"$I\"";
    word += quoted(a.substr(pos));
    line += (line.empty() ? "" : " ") + word;
  }
  return line;
}

Json read_manifest(const fs::path& dir) {
  std::ifstream in(dir / "campaign.json");
  if (!in) throw InputError(dir.string() + ": no campaign.json (ggtwin campaign submit first)");
  Json m = Json::parse(in, nullptr, false);
  if (!m.is_object() || !m.contains("tasks"))
    throw InputError((dir / "campaign.json").string() + ": not a campaign manifest");
  return m;
}

void write_manifest(const Json& m) {
  write_text_atomically(fs::path(m["dir"].get<std::string>()) / "campaign.json", m.dump(2) + "\n");
}

int max_array_size() {
  const Captured c = capture({"scontrol", "show", "config"});
  if (c.exit_code != 0) return 1001;  // Slurm's default
  std::istringstream in(c.output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("MaxArraySize", 0) == 0) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) return std::max(1, std::atoi(line.c_str() + eq + 1));
    }
  return 1001;
}

std::string sbatch(const std::vector<std::string>& extra, const fs::path& script) {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(script.string());
  const Captured c = capture(argv);
  if (c.exit_code != 0)
    throw std::runtime_error("sbatch " + script.string() + " failed (exit " +
                             std::to_string(c.exit_code) + "): " + c.output);
  std::string id = c.output.substr(0, c.output.find_first_of(";\n"));
  return id;
}

// Submits arrays for `shards` (chunks of max_array) and a merge job after them.
void submit_slurm(Json& m, const std::vector<int>& shards, std::ostream& out) {
  const fs::path dir = m["dir"].get<std::string>();
  fs::create_directories(dir / "slurm");
  fs::create_directories(dir / "logs");
  const Json& s = m["slurm"];
  const int chunk = std::max(1, s["max_array"].get<int>());
  std::vector<std::string> ids;
  for (std::size_t start = 0; start < shards.size(); start += static_cast<std::size_t>(chunk)) {
    const std::size_t end = std::min(shards.size(), start + static_cast<std::size_t>(chunk));
    const std::size_t k = m["arrays"].size();
    std::ostringstream sh;
    sh << "#!/bin/bash\n# ggtwin campaign: shards";
    for (std::size_t i = start; i < end; ++i) sh << " " << shards[i];
    sh << " of " << m["tasks"].get<int>() << "; each resumes where it stopped (--requeue)\n";
    sh << "#SBATCH --job-name=ggtwin-" << fs::path(m["scenario"].get<std::string>()).stem().string()
       << "\n";
    sh << "#SBATCH --array=0-" << (end - start - 1);
    if (s["throttle"].get<int>() > 0) sh << "%" << s["throttle"].get<int>();
    sh << "\n#SBATCH --cpus-per-task=" << m["threads"].get<int>() << "\n";
    sh << "#SBATCH --requeue\n";
    sh << "#SBATCH --output=" << (dir / "logs").string() << "/array" << k << "_%a.log\n";
    if (!s["partition"].get<std::string>().empty())
      sh << "#SBATCH --partition=" << s["partition"].get<std::string>() << "\n";
    if (!s["time"].get<std::string>().empty())
      sh << "#SBATCH --time=" << s["time"].get<std::string>() << "\n";
    sh << "SHARDS=(";
    for (std::size_t i = start; i < end; ++i) sh << (i > start ? " " : "") << shards[i];
    sh << ")\nI=${SHARDS[$SLURM_ARRAY_TASK_ID]}\n";
    sh << "exec " << shell_line(shard_command(m, 0)) << "\n";
    const fs::path script = dir / "slurm" / ("array" + std::to_string(k) + ".sbatch");
    write_text_atomically(script, sh.str());
    const std::string id = sbatch({}, script);
    Json shard_list = Json::array();
    for (std::size_t i = start; i < end; ++i) shard_list.push_back(shards[i]);
    m["arrays"].push_back({{"job_id", id}, {"shards", shard_list}, {"script", script.string()}});
    ids.push_back(id);
    out << "submitted array " << id << ": shards " << shards[start] << ".." << shards[end - 1]
        << "\n";
  }
  std::ostringstream mg;
  mg << "#!/bin/bash\n# ggtwin campaign: the shards merged once every array has succeeded\n";
  mg << "#SBATCH --job-name=ggtwin-merge\n#SBATCH --output=" << (dir / "logs").string()
     << "/merge_%j.log\n";
  if (!s["partition"].get<std::string>().empty())
    mg << "#SBATCH --partition=" << s["partition"].get<std::string>() << "\n";
  mg << "exec " << shell_line(merge_command(m)) << "\n";
  const fs::path merge_script = dir / "slurm" / "merge.sbatch";
  write_text_atomically(merge_script, mg.str());
  std::string dep = "--dependency=afterok";
  for (const auto& id : ids) dep += ":" + id;
  m["merge_job"] = sbatch({dep, "--kill-on-invalid-dep=yes"}, merge_script);
  out << "submitted merge job " << m["merge_job"].get<std::string>() << " after them\n";
  write_manifest(m);
}

// Runs `shards` locally, `jobs` at a time; returns the shards that failed.
std::vector<int> run_local(const Json& m, const std::vector<int>& shards, int jobs,
                           std::ostream& out) {
  const fs::path dir = m["dir"].get<std::string>();
  fs::create_directories(dir / "logs");
  std::map<pid_t, int> running;
  std::vector<int> failed;
  std::size_t next = 0, finished = 0;
  while (next < shards.size() || !running.empty()) {
    while (next < shards.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      const int i = shards[next++];
      running[spawn_logged(shard_command(m, i),
                           dir / "logs" / ("shard" + std::to_string(i) + ".log"))] = i;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int i = it->second;
    running.erase(it);
    ++finished;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) failed.push_back(i);
    out << "shard " << i << "/" << m["tasks"].get<int>() << (ok ? " done" : " FAILED (see logs)")
        << " (" << finished << "/" << shards.size() << ")\n"
        << std::flush;
  }
  return failed;
}

int merge_local(const Json& m, std::ostream& out) {
  const Captured c = capture(merge_command(m));
  out << c.output;
  return c.exit_code;
}

// Slurm's state of each queued array task: "JOB_TASK" -> state; empty where squeue fails.
std::map<std::string, std::string> queued_tasks(const Json& m, bool& squeue_ok) {
  std::map<std::string, std::string> states;
  std::string ids;
  for (const Json& a : m["arrays"])
    ids += (ids.empty() ? "" : ",") + a["job_id"].get<std::string>();
  if (m.contains("merge_job")) ids += (ids.empty() ? "" : ",") + m["merge_job"].get<std::string>();
  const Captured c = capture({"squeue", "-h", "-r", "-o", "%i %T", "-j", ids});
  squeue_ok = c.exit_code == 0;
  std::istringstream in(c.output);
  for (std::string id, state; in >> id >> state;) states[id] = state;
  return states;
}

struct ShardState {
  std::string state;  // done, RUNNING, PENDING, ..., failed, not started
  ShardProgress progress;
};

std::map<int, ShardState> shard_states(const Json& m, std::map<std::string, std::string>& queued,
                                       bool& squeue_ok) {
  const bool slurm = m["backend"] == "slurm";
  if (slurm) queued = queued_tasks(m, squeue_ok);
  std::map<int, std::string> task_of;  // shard -> its latest array task id
  for (const Json& a : m["arrays"]) {
    int idx = 0;
    for (const Json& s : a["shards"])
      task_of[s.get<int>()] = a["job_id"].get<std::string>() + "_" + std::to_string(idx++);
  }
  std::map<int, ShardState> out;
  for (int i = 1; i <= m["tasks"].get<int>(); ++i) {
    ShardState st;
    st.progress = shard_progress(shard_dir(m, i));
    if (st.progress.complete()) {
      st.state = "done";
    } else if (slurm && task_of.count(i) && queued.count(task_of[i])) {
      st.state = queued[task_of[i]];
    } else {
      st.state = st.progress.started ? "failed" : "not started";
    }
    out[i] = st;
  }
  return out;
}

// Whether DIR/merged holds the merged run (run.json) or suite (suite.json): both are
// written last.
bool merged(const Json& m) {
  const fs::path dir = fs::path(m["dir"].get<std::string>()) / "merged";
  return fs::exists(dir / "run.json") || fs::exists(dir / "suite.json");
}

}  // namespace

int campaign_submit(const CampaignSpec& spec, std::ostream& out) {
  if (spec.tasks < 1) throw InputError("--tasks must be at least 1");
  if (!fs::exists(spec.scenario))
    throw InputError(spec.scenario.string() + ": no such scenario file");
  const fs::path dir = fs::absolute(spec.dir);
  if (fs::exists(dir / "campaign.json"))
    throw InputError(dir.string() + " holds a campaign already (ggtwin campaign status|resubmit " +
                     dir.string() + ")");
  fs::create_directories(dir / "shards");
  Json m = {{"scenario", fs::absolute(spec.scenario).string()},
            {"dir", dir.string()},
            {"tasks", spec.tasks},
            {"threads", std::max(1, spec.threads)},
            {"backend", spec.slurm ? "slurm" : "local"},
            {"ggtwin", fs::read_symlink("/proc/self/exe").string()},
            {"arrays", Json::array()}};
  if (spec.seed) m["seed"] = *spec.seed;
  if (spec.trials) m["trials"] = *spec.trials;
  if (!spec.objects.empty()) m["objects"] = spec.objects;
  std::vector<int> all;
  for (int i = 1; i <= spec.tasks; ++i) all.push_back(i);
  if (spec.slurm) {
    const int limit = spec.max_array > 0 ? spec.max_array : max_array_size();
    m["slurm"] = {{"partition", spec.partition},
                  {"time", spec.time_limit},
                  {"max_array", limit},
                  {"throttle", spec.throttle}};
    write_manifest(m);
    submit_slurm(m, all, out);
    return 0;
  }
  m["local_jobs"] = std::max(1, spec.local_jobs);
  write_manifest(m);
  const std::vector<int> failed = run_local(m, all, spec.local_jobs, out);
  if (!failed.empty()) {
    out << failed.size() << " shard(s) failed; ggtwin campaign resubmit " << dir.string() << "\n";
    return 1;
  }
  return merge_local(m, out);
}

int campaign_status(const fs::path& dir_in, std::ostream& out) {
  const Json m = read_manifest(dir_in);
  std::map<std::string, std::string> queued;
  bool squeue_ok = true;
  const auto states = shard_states(m, queued, squeue_ok);
  std::map<std::string, int> counts;
  out << "shard  state         jobs\n";
  for (const auto& [i, st] : states) {
    char line[96];
    std::snprintf(line, sizeof line, "%5d  %-12s  %lld/%lld\n", i, st.state.c_str(),
                  static_cast<long long>(st.progress.done),
                  static_cast<long long>(st.progress.expected));
    out << line;
    ++counts[st.state];
  }
  const fs::path merged_dir = fs::path(m["dir"].get<std::string>()) / "merged";
  std::string merge_state = merged(m) ? "merged" : "not merged";
  if (merge_state != "merged" && m.contains("merge_job") &&
      queued.count(m["merge_job"].get<std::string>()))
    merge_state = "merge job " + queued[m["merge_job"].get<std::string>()];
  out << m["tasks"].get<int>() << " shards:";
  for (const auto& [state, n] : counts) out << " " << n << " " << state;
  out << "; " << merge_state << (merge_state == "merged" ? " into " + merged_dir.string() : "")
      << "\n";
  if (!squeue_ok) out << "(squeue failed: queued shards show as failed)\n";
  return 0;
}

int campaign_resubmit(const fs::path& dir_in, std::ostream& out) {
  Json m = read_manifest(dir_in);
  std::map<std::string, std::string> queued;
  bool squeue_ok = true;
  const auto states = shard_states(m, queued, squeue_ok);
  if (!squeue_ok)
    throw std::runtime_error("squeue failed: cannot tell the failed shards from the queued ones");
  std::vector<int> again;
  for (const auto& [i, st] : states)
    if (st.state == "failed" || st.state == "not started") again.push_back(i);
  if (again.empty()) {
    out << "no shard to resubmit";
    if (!merged(m) && m["backend"] == "local") {
      out << "; merging\n";
      return merge_local(m, out);
    }
    out << "\n";
    return 0;
  }
  if (m["backend"] == "slurm") {
    submit_slurm(m, again, out);
    return 0;
  }
  const std::vector<int> failed = run_local(m, again, m.value("local_jobs", 1), out);
  if (!failed.empty()) return 1;
  return merge_local(m, out);
}

}  // namespace ggtwin::cli
