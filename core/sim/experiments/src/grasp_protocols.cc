// Protocols "static", "dynamic", "clutter", "dynamic_clutter" and "kinematic_error"
// (paper Sec. VI): plan the jobs, run them in parallel (each on a rig of its own, so
// an attempt's outcome depends only on its seeds), commit their records to
// DIR/trials.jsonl in job order, resume what a killed run left, and summarise.
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "baseline_runs.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/operator_console.h"
#include "ggtwin/ordered_jobs.h"
#include "ggtwin/plugin_kind.h"
#include "ggtwin/progress_meter.h"
#include "ggtwin/protocol.h"
#include "ggtwin/rig.h"
#include "ggtwin/sim/grasp_summary.h"
#include "ggtwin/trial_log.h"
#include "grasp_job.h"
#include "grasp_protocol_config.h"
#include "real_grasp_job.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// What identifies a run in DIR/run.json: resuming with anything else would mix trials.
Json run_identity(const GraspProtocolConfig& c, const Scenario& scenario, std::uint64_t seed,
                  std::size_t jobs, const std::optional<RunShard>& shard) {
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
  // The plugin of each role: another gripper or camera is another run.
  Json roles = Json::object();
  for (const auto& [kind, binding] : scenario.roles) roles[to_string(kind)] = binding.plugin;
  id["roles"] = roles;
  // Another kind of error is another run: resuming must not mix them.
  if (c.pose_feedback == PoseFeedback::commanded) id["pose_feedback"] = "commanded";
  if (shard) id["shard"] = {{"index", shard->index}, {"count", shard->count}};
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
    if (a.is_object() && !a.contains("roles")) b.erase("roles");  // written before roles were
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
    if (ctx.scenario.role(PluginKind::world) == nullptr) return run_real(ctx);
    return run_twin(ctx);
  }

 private:
  // The run's folder: identity checked or written, trials.jsonl opened, and the jobs
  // still to do (all, less those a killed run completed, or the one job replayed).
  struct Results {
    std::unique_ptr<TrialLog> log;
    std::map<std::int64_t, std::vector<std::string>> resumed;
    std::vector<const GraspJob*> todo;
    std::size_t planned = 0;  // the jobs of this run (of its shard)
  };
  Results open_results(RunContext& ctx, const std::vector<GraspJob>& jobs, bool frames,
                       bool evidence) const {
    const std::filesystem::path& dir = ctx.options.out_dir;
    Results r;
    if (!dir.empty()) {
      std::filesystem::create_directories(dir);
      check_or_write_identity(
          dir, run_identity(cfg_, ctx.scenario, ctx.seed, jobs.size(), ctx.options.shard));
      if (frames) std::filesystem::create_directories(dir / "frames");
      if (evidence && ctx.options.evidence != EvidenceRecording::none)
        std::filesystem::create_directories(dir / "evidence");
      r.log = std::make_unique<TrialLog>(dir / "trials.jsonl");
      r.resumed = r.log->resumed();
    }
    const auto& only = ctx.options.only_job;
    if (only && (*only < 0 || *only >= static_cast<std::int64_t>(jobs.size())))
      throw InputError("job " + std::to_string(*only) + " is not in the run (it has " +
                       std::to_string(jobs.size()) + " jobs)");
    const auto& shard = ctx.options.shard;
    for (const auto& j : jobs)
      if (!r.resumed.count(j.index) && (!only || j.index == *only) &&
          (!shard || shard->has(j.index)))
        r.todo.push_back(&j);
    r.planned =
        shard
            ? static_cast<std::size_t>(std::count_if(
                  jobs.begin(), jobs.end(), [&](const GraspJob& j) { return shard->has(j.index); }))
            : jobs.size();
    return r;
  }

  void print_plan(RunContext& ctx, std::size_t jobs, std::size_t resumed, int threads) const {
    ctx.out << ctx.scenario.name << ": protocol " << protocol_name(kind_) << ", "
            << cfg_.objects.size() << " objects, " << cfg_.controllers.size() << " controller(s), "
            << cfg_.sigmas.size() << " sigma(s), " << jobs << " jobs";
    if (const auto& shard = ctx.options.shard)
      ctx.out << ", shard " << shard->index << "/" << shard->count;
    if (resumed > 0) ctx.out << " (" << resumed << " already done, resuming)";
    ctx.out << ", " << threads << " thread(s)\n";
  }

  // Every record of the run, resumed and new, in job order; the summary written.
  int summarise(RunContext& ctx, const std::vector<GraspJob>& jobs, const Results& res,
                std::vector<Json> fresh, int threads, std::chrono::steady_clock::time_point wall0,
                bool real) const {
    const std::filesystem::path& dir = ctx.options.out_dir;
    std::vector<Json> all;
    for (const auto& j : jobs)
      if (auto it = res.resumed.find(j.index); it != res.resumed.end())
        for (const auto& l : it->second) all.push_back(Json::parse(l));
    all.insert(all.end(), std::make_move_iterator(fresh.begin()),
               std::make_move_iterator(fresh.end()));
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
    if (real)
      ctx.out << "attempts " << summary["sim_time_s"].get<double>() << " s of "
              << summary["wall_time_s"].get<double>() << " s wall on the real rig\n";
    else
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

  int run_twin(RunContext& ctx) {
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

    Results res = open_results(ctx, jobs, cfg.save_failure_frames, true);
    const auto& only = ctx.options.only_job;
    std::vector<const GraspJob*>& todo = res.todo;
    const auto& resumed = res.resumed;
    TrialLog* log = res.log.get();

    // Jobs a baseline run already made (kinematic error's sigma = 0: the static runs)
    // take its records; the rest run.
    std::vector<std::optional<std::vector<Json>>> results(todo.size());
    std::size_t adopted = 0;
    if (!ctx.options.baseline_runs.empty() && !only) {
      const BaselineRuns baseline(ctx.options.baseline_runs, cfg, ctx.scenario, ctx.seed, ctx.out);
      for (std::size_t i = 0; i < todo.size() && !baseline.empty(); ++i) {
        Json r = baseline.adopt(*todo[i], ctx.scenario.name, dir,
                                ctx.options.evidence != EvidenceRecording::none);
        if (r.is_null()) continue;
        results[i] = std::vector<Json>{std::move(r)};
        ++adopted;
      }
      if (adopted > 0) ctx.out << adopted << " jobs taken from the baseline runs\n";
    }
    int threads = ctx.options.threads > 0
                      ? ctx.options.threads
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::max(1, std::min<int>(threads, static_cast<int>(todo.size() - adopted)));
    // One core per attempt: Mesa's software rasteriser would otherwise start a thread
    // per core in every attempt's camera. 0 rasterises in the attempt's own thread, which
    // also saves the hand-over to a rasteriser thread (measured: 4.4 -> 3.7 ms a frame).
    // The user's own setting wins.
    setenv("LP_NUM_THREADS", "0", 0);
    print_plan(ctx, jobs.size(), resumed.size(), threads);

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
    std::int64_t attempts_done = 0, successes_done = 0;
    for (const auto& [j, lines] : resumed)
      for (const auto& l : lines) {
        ++attempts_done;
        if (Json::parse(l).value("success", false)) ++successes_done;
      }
    for (const auto& r : results)
      if (r)
        for (const Json& rec : *r) {
          ++attempts_done;
          if (rec.value("success", false)) ++successes_done;
        }
    ProgressMeter progress(std::cerr, "attempts", only ? 1 : static_cast<std::int64_t>(res.planned),
                           static_cast<std::int64_t>(resumed.size() + adopted));
    std::int64_t jobs_done = static_cast<std::int64_t>(resumed.size() + adopted);
    // Jobs taken from a baseline run are committed in their place, not run again.
    struct JobOutcome {
      std::vector<Json> records;
      bool ran = false;
    };
    run_jobs_in_order<JobOutcome>(
        todo.size(), threads,
        [&] {
          return [&](std::size_t i) {
            if (results[i]) return JobOutcome{};
            return JobOutcome{run_grasp_job(jc, *todo[i]), true};
          };
        },
        [&](std::size_t i, JobOutcome&& o) {
          if (o.ran) results[i] = std::move(o.records);
          if (log) {
            std::vector<std::string> lines;
            for (const auto& r : *results[i]) lines.push_back(r.dump());
            log->append_job(lines);
          }
          if (!o.ran) return;
          for (const auto& r : *results[i]) {
            ++attempts_done;
            if (r.value("success", false)) ++successes_done;
          }
          ++jobs_done;
          progress.update(jobs_done, "success " + std::to_string(successes_done) + "/" +
                                         std::to_string(attempts_done));
        });
    progress.finish("success " + std::to_string(successes_done) + "/" +
                    std::to_string(attempts_done));

    std::vector<Json> fresh;
    for (auto& r : results)
      if (r) fresh.insert(fresh.end(), r->begin(), r->end());
    return summarise(ctx, jobs, res, std::move(fresh), threads, wall0, false);
  }

  int run_real(RunContext& ctx);

  GraspProtocolKind kind_;
  GraspProtocolConfig cfg_;
};

// A real rig: one attempt at a time on the hardware, opened once per controller; the
// operator places each object and confirms before the arm moves.
int GraspProtocol::run_real(RunContext& ctx) {
  const auto wall0 = std::chrono::steady_clock::now();
  const GraspProtocolConfig& cfg = cfg_;
  if (cfg.clutter())
    throw ConfigError(ctx.scenario.file.string() + ": protocol '" + protocol_name(kind_) +
                      "' needs a simulated world (world: sim_world): on a real rig the run "
                      "cannot tell which object left the pile");
  if (ctx.options.only_job)
    throw InputError("replays (ggtwin analyze --what-if) need a twin run; " + ctx.scenario.name +
                     " has no world");
  if (ctx.options.shard)
    throw InputError("--shard: " + ctx.scenario.name + " runs on one real rig, not in slices");
  const std::vector<GraspJob> jobs = plan_grasp_jobs(cfg, ctx.seed);
  if (jobs.empty()) throw ConfigError(ctx.scenario.file.string() + ": the run has no attempts");
  // The hardware opened before anything is written: a rig that cannot start leaves no
  // output behind.
  std::optional<Scenario> scenario;  // outlives the rig, which refers to it
  std::unique_ptr<Rig> rig;
  std::size_t rig_controller = jobs.front().controller;
  scenario = job_scenario(ctx.scenario, cfg.controllers[rig_controller]);
  rig = std::make_unique<Rig>(*scenario, ctx.registry, jobs.front().attempt_seed);
  Results res = open_results(ctx, jobs, true, false);
  const std::filesystem::path& dir = ctx.options.out_dir;
  print_plan(ctx, jobs.size(), res.resumed.size(), 1);
  OperatorConsole console(ctx.options.operator_in ? *ctx.options.operator_in : std::cin,
                          ctx.options.operator_out ? *ctx.options.operator_out : std::cerr);

  Eigen::Isometry3d T_start = Eigen::Isometry3d::Identity();
  double closed_empty_width_m = -1.0;
  std::int64_t attempts_done = 0, successes_done = 0;
  for (const auto& [j, lines] : res.resumed)
    for (const auto& l : lines) {
      ++attempts_done;
      if (Json::parse(l).value("success", false)) ++successes_done;
    }
  ProgressMeter progress(std::cerr, "attempts", static_cast<std::int64_t>(jobs.size()),
                         static_cast<std::int64_t>(res.resumed.size()));
  std::vector<Json> fresh;
  for (const GraspJob* job : res.todo) {
    if (rig_controller != job->controller) {
      rig.reset();
      scenario = job_scenario(ctx.scenario, cfg.controllers[job->controller]);
      rig = std::make_unique<Rig>(*scenario, ctx.registry, job->attempt_seed);
      rig_controller = job->controller;
    }
    if (closed_empty_width_m < 0.0) {
      T_start = rig->arm().T_base_tool();
      console.confirm("the gripper closes once, empty, to measure itself: hands clear");
      closed_empty_width_m = measure_closed_empty_width(*rig, cfg.control_rate_hz);
      ctx.out << "gripper closed empty: " << 1000.0 * closed_empty_width_m << " mm\n";
    }
    RealJobContext jc{
        cfg,     ctx.scenario.name,        *rig,
        console, ctx.options.ask_operator, dir.empty() ? std::filesystem::path{} : dir / "frames",
        T_start, closed_empty_width_m};
    std::vector<Json> recs = run_real_grasp_job(jc, *job);
    std::vector<std::string> lines;
    for (const Json& r : recs) {
      ++attempts_done;
      if (r.value("success", false)) ++successes_done;
      lines.push_back(r.dump());
    }
    if (res.log) res.log->append_job(lines);
    progress.update(attempts_done, "success " + std::to_string(successes_done) + "/" +
                                       std::to_string(attempts_done));
    clear_real_attempt(jc, recs.back());
    fresh.insert(fresh.end(), recs.begin(), recs.end());
  }
  progress.finish("success " + std::to_string(successes_done) + "/" +
                  std::to_string(attempts_done));
  return summarise(ctx, jobs, res, std::move(fresh), 1, wall0, true);
}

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
