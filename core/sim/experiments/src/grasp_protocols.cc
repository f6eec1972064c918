// Protocols "static", "dynamic", "clutter", "dynamic_clutter" and "kinematic_error"
// (paper Sec. VI): plan the jobs, run them in parallel (each on a rig of its own, so
// an attempt's outcome depends only on its seeds), commit their records to
// DIR/trials.jsonl in job order, resume what a killed run left, and summarise.
#include <atomic>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/progress_meter.h"
#include "ggtwin/protocol.h"
#include "ggtwin/sim/grasp_summary.h"
#include "ggtwin/trial_log.h"
#include "grasp_job.h"
#include "grasp_protocol_config.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// What identifies a run in DIR/run.json: resuming with anything else would mix trials.
Json run_identity(const GraspProtocolConfig& c, const Scenario& scenario, std::uint64_t seed,
                  std::size_t jobs) {
  Json objects = Json::array();
  for (const auto& o : c.objects) objects.push_back(o.set + "/" + o.name);
  Json controllers = Json::array();
  for (const auto& v : c.controllers) controllers.push_back(v.plugin);
  Json id = {{"scenario", scenario.name},
             {"scenario_file", scenario.file.string()},
             {"protocol", protocol_name(c.kind)},
             {"seed", seed},
             {"trials", c.trials},
             {"objects", objects},
             {"controllers", controllers},
             {"sigmas", c.sigmas},
             {"jobs", jobs}};
  // Another kind of error is another run: resuming must not mix them.
  if (c.pose_feedback == PoseFeedback::commanded) id["pose_feedback"] = "commanded";
  return id;
}

void check_or_write_identity(const std::filesystem::path& dir, const Json& identity) {
  const auto file = dir / "run.json";
  if (std::filesystem::exists(file)) {
    std::ifstream in(file);
    const Json old = Json::parse(in, nullptr, false);
    Json a = old, b = identity;
    if (a.is_object()) a.erase("scenario_file");
    b.erase("scenario_file");
    if (old.is_discarded() || a != b)
      throw InputError(dir.string() + " holds results of a different run (" + file.string() +
                       "); give another --out or remove it");
    return;
  }
  write_text_atomically(file, identity.dump(2) + "\n");
}

class GraspProtocol final : public Protocol {
 public:
  explicit GraspProtocol(GraspProtocolKind kind) : kind_(kind) {}

  void configure(const Params& params) override {
    throw ConfigError(params.mark().str() + ": the grasp protocols need the scenario to configure");
  }
  void configure_for_run(const Params& params, const Scenario& scenario,
                         const RunOptions& options) override {
    cfg_ = read_grasp_protocol_config(kind_, params, scenario, options);
  }

  int run(RunContext& ctx) override {
    const auto wall0 = std::chrono::steady_clock::now();
    const GraspProtocolConfig& cfg = cfg_;
    const std::vector<GraspJob> jobs = plan_grasp_jobs(cfg, ctx.seed);
    const std::filesystem::path& dir = ctx.options.out_dir;

    // One job's rig built and checked before anything is written: a configuration no
    // job can run leaves no output behind.
    if (!jobs.empty())
      check_grasp_job_setup(
          {cfg, ctx.scenario, ctx.registry, {}, EvidenceRecording::none, {}, nullptr, 0, false},
          jobs.front());

    std::unique_ptr<TrialLog> log;
    std::map<std::int64_t, std::vector<std::string>> resumed;
    if (!dir.empty()) {
      std::filesystem::create_directories(dir);
      check_or_write_identity(dir, run_identity(cfg, ctx.scenario, ctx.seed, jobs.size()));
      if (cfg.save_failure_frames) std::filesystem::create_directories(dir / "frames");
      if (ctx.options.evidence != EvidenceRecording::none)
        std::filesystem::create_directories(dir / "evidence");
      log = std::make_unique<TrialLog>(dir / "trials.jsonl");
      resumed = log->resumed();
    }
    const auto& only = ctx.options.only_job;
    if (only && (*only < 0 || *only >= static_cast<std::int64_t>(jobs.size())))
      throw InputError("job " + std::to_string(*only) + " is not in the run (it has " +
                       std::to_string(jobs.size()) + " jobs)");
    std::vector<const GraspJob*> todo;
    for (const auto& j : jobs)
      if (!resumed.count(j.index) && (!only || j.index == *only)) todo.push_back(&j);

    int threads = ctx.options.threads > 0
                      ? ctx.options.threads
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
    // One core per attempt: Mesa's software rasteriser would otherwise start a thread
    // per core in every attempt's camera. 0 rasterises in the attempt's own thread, which
    // also saves the hand-over to a rasteriser thread (measured: 4.4 -> 3.7 ms a frame).
    // The user's own setting wins.
    setenv("LP_NUM_THREADS", "0", 0);
    ctx.out << ctx.scenario.name << ": protocol " << protocol_name(kind_) << ", "
            << cfg.objects.size() << " objects, " << cfg.controllers.size() << " controller(s), "
            << cfg.sigmas.size() << " sigma(s), " << jobs.size() << " jobs";
    if (!resumed.empty()) ctx.out << " (" << resumed.size() << " already done, resuming)";
    ctx.out << ", " << threads << " thread(s)\n";

    JobContext jc{
        cfg,
        ctx.scenario,
        ctx.registry,
        (!dir.empty() && cfg.save_failure_frames) ? dir / "frames" : std::filesystem::path{},
        EvidenceRecording::none,
        {},
        nullptr,
        0,
        false};
    jc.evidence = ctx.options.evidence;
    if (!dir.empty() && ctx.options.evidence != EvidenceRecording::none)
      jc.evidence_dir = dir / "evidence";
    if (only) {
      jc.what_if = &ctx.options.what_if;
      jc.what_if_attempt = ctx.options.what_if_attempt;
      jc.stop_after_what_if = true;
    }
    std::vector<std::optional<std::vector<Json>>> results(todo.size());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // results, commit position, tallies, first error
    std::size_t committed = 0;
    std::exception_ptr error;
    std::int64_t attempts_done = 0, successes_done = 0;
    for (const auto& [j, lines] : resumed)
      for (const auto& l : lines) {
        ++attempts_done;
        if (Json::parse(l).value("success", false)) ++successes_done;
      }
    ProgressMeter progress(std::cerr, "attempts", only ? 1 : static_cast<std::int64_t>(jobs.size()),
                           static_cast<std::int64_t>(resumed.size()));
    std::int64_t jobs_done = static_cast<std::int64_t>(resumed.size());

    auto worker = [&] {
      while (!stop) {
        const std::size_t i = next++;
        if (i >= todo.size()) return;
        std::vector<Json> recs;
        try {
          recs = run_grasp_job(jc, *todo[i]);
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!error) error = std::current_exception();
          stop = true;
          return;
        }
        std::lock_guard lock(mutex);
        for (const auto& r : recs) {
          ++attempts_done;
          if (r.value("success", false)) ++successes_done;
        }
        results[i] = std::move(recs);
        // Commit in job order, so the file is the same whatever the thread count.
        while (committed < results.size() && results[committed]) {
          if (log) {
            std::vector<std::string> lines;
            for (const auto& r : *results[committed]) lines.push_back(r.dump());
            log->append_job(lines);
          }
          ++committed;
        }
        ++jobs_done;
        progress.update(jobs_done, "success " + std::to_string(successes_done) + "/" +
                                       std::to_string(attempts_done));
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    progress.finish("success " + std::to_string(successes_done) + "/" +
                    std::to_string(attempts_done));

    std::vector<Json> all;
    for (const auto& j : jobs) {
      if (auto it = resumed.find(j.index); it != resumed.end()) {
        for (const auto& l : it->second) all.push_back(Json::parse(l));
      }
    }
    for (auto& r : results)
      if (r) all.insert(all.end(), r->begin(), r->end());
    std::sort(all.begin(), all.end(), [](const Json& a, const Json& b) {
      return std::make_pair(a["job"].get<std::int64_t>(), a.value("attempt_in_run", 0)) <
             std::make_pair(b["job"].get<std::int64_t>(), b.value("attempt_in_run", 0));
    });
    SummaryInputs si;
    si.scenario = ctx.scenario.name;
    si.protocol = protocol_name(kind_);
    si.seed = ctx.seed;
    si.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    si.threads = threads;
    const Json summary = summarize_trials(all, si);
    print_trial_table(summary, ctx.out);
    ctx.out << "sim " << summary["sim_time_s"].get<double>() << " s in "
            << summary["wall_time_s"].get<double>() << " s wall ("
            << summary["sim_time_s"].get<double>() /
                   std::max(1e-9, summary["wall_time_s"].get<double>())
            << "x real time on " << threads << " thread(s))\n";
    if (!dir.empty()) {
      write_text_atomically(dir / "summary.json", summary.dump(2) + "\n");
      ctx.out << "wrote " << (dir / "trials.jsonl").string() << " and "
              << (dir / "summary.json").string() << " (ggtwin report " << dir.string()
              << " for the HTML page)\n";
    }
    return 0;
  }

 private:
  GraspProtocolKind kind_;
  GraspProtocolConfig cfg_;
};

const bool registered = [] {
  for (GraspProtocolKind k :
       {GraspProtocolKind::static_objects, GraspProtocolKind::dynamic, GraspProtocolKind::clutter,
        GraspProtocolKind::dynamic_clutter, GraspProtocolKind::kinematic_error}) {
    protocol_factories()[protocol_name(k)] = [k] { return std::make_unique<GraspProtocol>(k); };
  }
  return true;
}();

}  // namespace
}  // namespace ggtwin::sim
