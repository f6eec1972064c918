// `ggtwin compare A B`: two runs side by side (run_comparison.h). `ggtwin compare RUN
// paper`: a run's rows against the paper's figures (paper.yaml). `ggtwin compare
// --ranking sim:DIR,... real:DIR,...`: how well the twin's success rates rank policies as
// the real robot does (Pearson r and mean maximum rank violation, bootstrap intervals).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "comma_list.h"
#include "commands.h"
#include "eval_comparison.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/rate_comparison.h"
#include "ggtwin/scenario_suite.h"
#include "ggtwin/wilson_interval.h"
#include "paired_frames.h"
#include "run_comparison.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

struct Args {
  std::vector<std::string> runs;
  std::vector<std::string> ranking;
  bool json = false;
  std::string html;
  std::string paper_file;
  int bootstrap = 2000;
  std::uint64_t seed = 1;
};

std::filesystem::path trials_of(const std::string& dir) {
  const std::filesystem::path d(dir);
  if (!std::filesystem::is_directory(d))
    throw InputError(dir + ": not a run folder (ggtwin run SCENARIO --out DIR makes one)");
  return d / "trials.jsonl";
}

Json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(file.string() + ": not JSON");
  return j;
}

std::filesystem::path default_paper_file() {
  for (const char* dir : {GGTWIN_SOURCE_SCENARIO_DIR, GGTWIN_INSTALL_SCENARIO_DIR}) {
    const std::filesystem::path f = std::filesystem::path(dir) / "paper.yaml";
    if (std::filesystem::exists(f)) return f;
  }
  throw InputError("paper.yaml not found in " + std::string(GGTWIN_SOURCE_SCENARIO_DIR) + " or " +
                   GGTWIN_INSTALL_SCENARIO_DIR + " (give --paper FILE)");
}

// The paper's rows as a run of its own: for each figure of the run's scenario, that
// many successes of that many attempts (a percentage of the run's own attempts in the
// row, as the paper ran as many).
RunRecords paper_as_run(const std::vector<Json>& run, const std::filesystem::path& paper_file) {
  const Suite suite = load_suite(paper_file);
  std::string scenario = run.front().value("scenario", "");
  const SuiteMember* member = nullptr;
  for (const SuiteMember& m : suite.members)
    if (m.name == scenario) member = &m;
  if (member == nullptr)
    throw InputError("the paper (" + paper_file.string() + ") has no figures for scenario '" +
                     scenario + "'");
  RunRecords paper{"paper (" + paper_file.filename().string() + ")", {}};
  const std::string run_set = run.front().value("object_set", "");
  for (const auto& [row, figure] : member->paper) {
    // Rows are "controller" or "set/controller/sigma".
    std::string set, controller = row, sigma;
    if (const auto a = row.find('/'); a != std::string::npos) {
      const auto b = row.find('/', a + 1);
      set = row.substr(0, a);
      controller = row.substr(a + 1, b - a - 1);
      sigma = b == std::string::npos ? "" : row.substr(b + 1);
    }
    double sigma_value = 0.0;
    if (!sigma.empty()) {
      char* end = nullptr;
      sigma_value = std::strtod(sigma.c_str(), &end);
      if (end == sigma.c_str() || *end != '\0')
        throw InputError(paper_file.string() + ": row '" + row +
                         "': the sigma after the last '/' is not a number");
    }
    std::int64_t attempts = 0;
    for (const Json& t : run) {
      if (t.value("controller", "") != controller) continue;
      if (!set.empty() && t.value("object_set", "") != set) continue;
      if (!sigma.empty() && std::abs(t.value("sigma", 0.0) - sigma_value) > 1e-9) continue;
      ++attempts;
    }
    const auto count = paper_count(figure, attempts);
    if (!count || count->second == 0) continue;
    for (std::int64_t i = 0; i < count->second; ++i) {
      Json t{{"scenario", scenario},
             {"protocol", "paper"},
             {"controller", controller},
             {"object", set.empty() ? run_set : set},
             {"object_set", set.empty() ? run_set : set},
             {"sigma", sigma_value},
             {"attempt", i},
             {"success", i < count->first},
             {"outcome", i < count->first ? "held" : "failed"}};
      paper.trials.push_back(std::move(t));
    }
  }
  if (paper.trials.empty())
    throw InputError("no row of '" + scenario + "' has a figure in the paper to compare with");
  return paper;
}

// A row of the paper: object set, controller and sigma.
std::string paper_row(const Json& t) {
  char sigma[32];
  std::snprintf(sigma, sizeof sigma, "%g", t.value("sigma", 0.0));
  return t.value("object_set", "") + "|" + t.value("controller", "") + "|" + sigma;
}

// The run's attempts in the rows the paper gives a figure for, regrouped as the paper
// reports them (per object set, not per object); they keep their protocol, so that
// none pairs with the paper's.
RunRecords as_paper_rows(const RunRecords& run, const RunRecords& paper) {
  std::set<std::string> rows;
  for (const Json& t : paper.trials) rows.insert(paper_row(t));
  RunRecords out{run.label, {}};
  std::map<std::string, std::int64_t> index;
  for (Json t : run.trials) {
    if (!rows.count(paper_row(t))) continue;
    const std::string set = t.value("object_set", "");
    t["object"] = set;
    const std::string key =
        set + "|" + t.value("controller", "") + "|" + std::to_string(t.value("sigma", 0.0));
    t["attempt"] = index[key]++;
    out.trials.push_back(std::move(t));
  }
  return out;
}

double rate_of(const std::vector<Json>& trials) {
  std::int64_t s = 0;
  for (const Json& t : trials) s += t.value("success", false) ? 1 : 0;
  return trials.empty() ? 0.0 : static_cast<double>(s) / static_cast<double>(trials.size());
}

std::vector<std::string> split_runs(const std::string& spec, const std::string& kind) {
  if (spec.rfind(kind + ":", 0) != 0) throw InputError("--ranking wants " + kind + ":DIR,DIR,...");
  return split_list(spec.substr(kind.size() + 1));
}

int run_ranking(const Args& a) {
  if (a.ranking.size() != 2)
    throw InputError("--ranking wants two lists: sim:DIR,DIR,... real:DIR,DIR,...");
  const std::vector<std::string> sim_dirs = split_runs(a.ranking[0], "sim");
  const std::vector<std::string> real_dirs = split_runs(a.ranking[1], "real");
  if (sim_dirs.size() != real_dirs.size())
    throw InputError("--ranking: " + std::to_string(sim_dirs.size()) + " twin runs but " +
                     std::to_string(real_dirs.size()) + " real ones (one of each per policy)");
  if (sim_dirs.size() < 2) throw InputError("--ranking needs at least two policies");
  std::vector<std::vector<Json>> sim, real;
  for (const auto& d : sim_dirs) sim.push_back(read_trial_records(trials_of(d)));
  for (const auto& d : real_dirs) real.push_back(read_trial_records(trials_of(d)));
  std::vector<double> sim_rate, real_rate;
  for (const auto& t : sim) sim_rate.push_back(rate_of(t));
  for (const auto& t : real) real_rate.push_back(rate_of(t));
  const double r = pearson_r(sim_rate, real_rate);
  const double mmrv = mean_maximum_rank_violation(sim_rate, real_rate);
  // Bootstrap: resample each run's attempts with replacement, recompute both measures.
  std::mt19937_64 rng(a.seed);
  std::vector<double> rs, ms;
  for (int k = 0; k < a.bootstrap; ++k) {
    std::vector<double> s(sim.size()), q(real.size());
    for (std::size_t i = 0; i < sim.size(); ++i) {
      for (auto* side : {&sim, &real}) {
        const std::vector<Json>& t = (*side)[i];
        std::uniform_int_distribution<std::size_t> pick(0, t.size() - 1);
        std::int64_t held = 0;
        for (std::size_t n = 0; n < t.size(); ++n) held += t[pick(rng)].value("success", false);
        (side == &sim ? s : q)[i] = static_cast<double>(held) / static_cast<double>(t.size());
      }
    }
    const double rk = pearson_r(s, q);
    if (!std::isnan(rk)) rs.push_back(rk);
    ms.push_back(mean_maximum_rank_violation(s, q));
  }
  auto percentile = [](std::vector<double> v, double p) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(
        std::clamp(p * static_cast<double>(v.size() - 1), 0.0, static_cast<double>(v.size() - 1)))];
  };
  Json out{{"policies", Json::array()},
           {"pearson_r", std::isnan(r) ? Json(nullptr) : Json(r)},
           {"pearson_r_ci95", {percentile(rs, 0.025), percentile(rs, 0.975)}},
           {"mmrv", mmrv},
           {"mmrv_ci95", {percentile(ms, 0.025), percentile(ms, 0.975)}},
           {"bootstrap", a.bootstrap},
           {"seed", a.seed}};
  for (std::size_t i = 0; i < sim.size(); ++i)
    out["policies"].push_back({{"sim", sim_dirs[i]},
                               {"real", real_dirs[i]},
                               {"sim_rate", sim_rate[i]},
                               {"real_rate", real_rate[i]},
                               {"sim_attempts", sim[i].size()},
                               {"real_attempts", real[i].size()}});
  if (a.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (std::size_t i = 0; i < sim.size(); ++i)
    std::printf("%-40s twin %5.1f %%   real %5.1f %%\n", sim_dirs[i].c_str(), 100 * sim_rate[i],
                100 * real_rate[i]);
  std::printf("Pearson r %.3f [%.3f, %.3f]; MMRV %.3f [%.3f, %.3f] (bootstrap %d, seed %llu)\n", r,
              percentile(rs, 0.025), percentile(rs, 0.975), mmrv, percentile(ms, 0.025),
              percentile(ms, 0.975), a.bootstrap, static_cast<unsigned long long>(a.seed));
  return 0;
}

int run_compare(const Args& a) {
  if (!a.ranking.empty()) {
    if (!a.runs.empty()) throw InputError("give either two runs or --ranking, not both");
    return run_ranking(a);
  }
  if (a.runs.size() != 2) throw InputError("compare wants two runs: A B (or RUN paper)");
  // Two detector evaluations of real frames (ggtwin eval --dataset masks:DIR --out).
  const auto results_of = [](const std::string& dir) {
    return std::filesystem::path(dir) / "results.json";
  };
  if (a.runs[1] != "paper" && std::filesystem::exists(results_of(a.runs[0])) &&
      std::filesystem::exists(results_of(a.runs[1]))) {
    if (!a.html.empty()) throw InputError("--html is for runs, not detector evaluations");
    const EvalResults ea{a.runs[0], read_json_file(results_of(a.runs[0]))};
    const EvalResults eb{a.runs[1], read_json_file(results_of(a.runs[1]))};
    const Json c = compare_evaluations(ea, eb);
    if (a.json)
      std::cout << c.dump(2) << "\n";
    else
      print_evaluation_comparison(c, std::cout);
    return 0;
  }
  RunRecords first{a.runs[0], read_trial_records(trials_of(a.runs[0]))};
  RunRecords second;
  if (a.runs[1] == "paper") {
    const std::filesystem::path file =
        a.paper_file.empty() ? default_paper_file() : std::filesystem::path(a.paper_file);
    second = paper_as_run(first.trials, file);
    first = as_paper_rows(first, second);
  } else {
    second = {a.runs[1], read_trial_records(trials_of(a.runs[1]))};
  }
  const Json c = compare_runs(first, second);
  if (!a.html.empty()) {
    std::string page = comparison_html(c);
    // Two runs' folders: their paired attempts' depth frames side by side.
    if (a.runs[1] != "paper") page += write_paired_frames(first, second, a.html);
    write_text_atomically(a.html, page);
  }
  if (a.json)
    std::cout << c.dump(2) << "\n";
  else
    print_comparison(c, std::cout);
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Compare two runs attempt by attempt (A B), a run with the paper (RUN paper), "
      "or the twin's ranking of policies with the real robot's (--ranking)");
  c->add_option("runs", args->runs, "Two run folders, or a run folder and the word paper");
  c->add_option("--ranking", args->ranking,
                "sim:DIR,DIR,... real:DIR,DIR,...: one twin and one real run per policy")
      ->expected(2);
  c->add_flag("--json", args->json, "Print the comparison as JSON");
  c->add_option("--html", args->html, "Also write the comparison as an HTML page here");
  c->add_option("--paper", args->paper_file,
                "The paper's figures (default: apps/scenarios/paper.yaml)");
  c->add_option("--bootstrap", args->bootstrap, "Bootstrap resamples for --ranking intervals")
      ->check(CLI::Range(100, 1000000))
      ->capture_default_str();
  c->add_option("--seed", args->seed, "Seed of the bootstrap")->capture_default_str();
  c->callback([args, &run] { run = [args] { return run_compare(*args); }; });
}

}  // namespace ggtwin::cli
