// `ggtwin analyze RUN [--attempt N] [--json] [--html OUT] [--what-if SPEC] [--scenario F]`:
// names the root cause of every failed attempt of a twin run or of each member of a
// suite's folder (failure_classes.h),
// shows the evidence, and replays one attempt with one factor changed to see whether
// the outcome flips (what_if_replay.h).
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "analysis_page.h"
#include "commands.h"
#include "failure_classes.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "html_text.h"
#include "trial_records.h"
#include "what_if_replay.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

struct AnalyzeArgs {
  std::string run;
  std::string attempt;
  bool json = false;
  std::string html;
  std::string what_if;
  std::string scenario;
};

// "N" (job N, its first attempt) or "J:K" (attempt K of clutter job J).
std::pair<std::int64_t, int> parse_attempt(const std::string& s) {
  const auto bad = [&s] {
    return InputError("--attempt '" + s + "': expected a job number N or J:K (attempt K of job J)");
  };
  try {
    std::size_t used = 0;
    const std::size_t colon = s.find(':');
    const std::int64_t job = std::stoll(s.substr(0, colon), &used);
    if (used != (colon == std::string::npos ? s.size() : colon) || job < 0) throw bad();
    int k = 0;
    if (colon != std::string::npos) {
      k = std::stoi(s.substr(colon + 1), &used);
      if (used != s.size() - colon - 1 || k < 0) throw bad();
    }
    return {job, k};
  } catch (const std::logic_error&) {
    throw bad();
  }
}

Json verdict_json(const Json& r, const FailureVerdict& v) {
  return {{"attempt", attempt_key(r)},
          {"job", r.value("job", 0)},
          {"attempt_in_run", r.value("attempt_in_run", 0)},
          {"object", r.value("object", "")},
          {"controller", r.value("controller", "")},
          {"outcome", r.value("outcome", "")},
          {"class", v.cls},
          {"detail", v.detail},
          {"t_s", v.t_s >= 0 ? Json(v.t_s) : Json(nullptr)},
          {"evidence", v.used_evidence}};
}

std::string label_of(const std::string& id) {
  for (const FailureClass& c : failure_classes())
    if (c.id == id) return c.label;
  return id;
}

// Replays `record` with each change; prints and returns what each did to the outcome.
Json run_what_ifs(const std::filesystem::path& dir, const Json& record,
                  const std::vector<WhatIfChange>& changes,
                  const std::optional<std::filesystem::path>& scenario, bool quiet) {
  Json out = Json::array();
  const bool was = record.value("success", false);
  const ReplaySource source(dir, scenario);
  int done = 0;
  for (const WhatIfChange& c : changes) {
    if (!quiet)
      std::cerr << "what-if " << ++done << "/" << changes.size() << ": " << c.spec << " ...\n";
    const Replay rp = source.replay(record, c);
    const bool now = rp.record.value("success", false);
    Json e = {{"what_if", c.spec},   {"size", c.size},
              {"success", now},      {"outcome", rp.record.value("outcome", "")},
              {"flips", now != was}, {"replay_dir", rp.dir.string()}};
    if (c.change.neutral()) {
      // A faithful replay: the same record, and the same evidence where the run kept it.
      e["identical"] = replay_comparable(rp.record) == replay_comparable(record);
      const Json ev0 = read_evidence(dir, record);
      e["evidence_identical"] =
          ev0.is_null() ? Json(nullptr) : Json(ev0 == read_evidence(rp.dir, rp.record));
    } else if (!now) {
      const Json ev = read_evidence(rp.dir, rp.record);
      e["class"] = classify_failure(rp.record, ev.is_null() ? nullptr : &ev).cls;
    }
    if (!quiet) {
      std::cout << "  " << std::left << std::setw(16) << c.spec << " -> "
                << rp.record.value("outcome", "");
      if (e.contains("identical")) {
        std::cout << (e["identical"].get<bool>() ? "  (record identical to the original"
                                                 : "  (record DIFFERS from the original");
        if (e["evidence_identical"].is_boolean())
          std::cout << (e["evidence_identical"].get<bool>() ? ", evidence identical)"
                                                            : ", evidence DIFFERS)");
        else
          std::cout << ")";
      } else if (now != was)
        std::cout << "  (flips: " << (now ? "saved" : "now fails") << ")";
      std::cout << "\n";
    }
    out.push_back(std::move(e));
  }
  return out;
}

// The class table of `failed` among `attempts`, with up to three examples a class.
Json class_summary(const std::string& run, std::size_t attempts,
                   const std::map<std::string, std::vector<std::string>>& by_class,
                   std::size_t failed) {
  Json summary = {
      {"run", run}, {"attempts", attempts}, {"failed", failed}, {"classes", Json::array()}};
  for (const FailureClass& c : failure_classes()) {
    const auto it = by_class.find(c.id);
    const std::size_t n = it == by_class.end() ? 0 : it->second.size();
    Json examples = Json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(3, n); ++i) examples.push_back(it->second[i]);
    summary["classes"].push_back({{"id", c.id},
                                  {"label", c.label},
                                  {"rule", c.rule},
                                  {"count", n},
                                  {"share", failed == 0 ? 0.0 : double(n) / failed},
                                  {"examples", examples}});
  }
  const auto it = by_class.find("unexplained");
  summary["unexplained_share"] =
      failed == 0 || it == by_class.end() ? 0.0 : double(it->second.size()) / failed;
  return summary;
}

struct RunAnalysis {
  std::vector<Json> records;
  std::vector<AnalysedAttempt> failed;
  std::map<std::string, std::vector<std::string>> by_class;  // attempt keys per class
  Json summary;
};

RunAnalysis analyse_run(const std::filesystem::path& dir) {
  RunAnalysis out;
  out.records = read_trial_records(dir / "trials.jsonl");
  for (const Json& r : out.records) {
    if (r.value("success", false)) continue;
    AnalysedAttempt x{r, read_evidence(dir, r), {}};
    x.verdict = classify_failure(r, x.evidence.is_null() ? nullptr : &x.evidence);
    out.by_class[x.verdict.cls].push_back(attempt_key(r));
    out.failed.push_back(std::move(x));
  }
  out.summary = class_summary(dir.string(), out.records.size(), out.by_class, out.failed.size());
  return out;
}

void print_class_table(const Json& summary) {
  std::cout << summary["run"].get<std::string>() << ": " << summary["attempts"] << " attempts, "
            << summary["failed"] << " failed\n";
  std::cout << std::left << std::setw(40) << "class" << std::right << std::setw(6) << "count"
            << std::setw(7) << "share"
            << "  examples\n";
  for (const Json& c : summary["classes"]) {
    if (c["count"].get<std::size_t>() == 0) continue;
    std::cout << std::left << std::setw(40) << c["label"].get<std::string>() << std::right
              << std::setw(6) << c["count"].get<std::size_t>() << std::setw(6)
              << std::lround(100.0 * c["share"].get<double>()) << "%  ";
    for (const Json& e : c["examples"]) std::cout << e.get<std::string>() << " ";
    std::cout << "\n";
  }
  std::cout << "unexplained: " << std::lround(100.0 * summary["unexplained_share"].get<double>())
            << "%\n";
}

// A suite's folder (DIR/suite.json): each member analysed in its own folder, and the
// classes over all of them; --html writes each member's page and an index over them.
int analyze_suite(const AnalyzeArgs& a, const std::filesystem::path& dir) {
  if (!a.attempt.empty() || !a.what_if.empty())
    throw InputError(dir.string() + " is a suite: give --attempt and --what-if a member's folder");
  std::ifstream in(dir / "suite.json");
  const Json suite = Json::parse(in, nullptr, false);
  if (suite.is_discarded() || !suite.contains("members") || !suite["members"].is_array())
    throw InputError((dir / "suite.json").string() + ": not a suite record");
  std::map<std::string, std::vector<std::string>> by_class;
  std::size_t attempts = 0, failed = 0;
  Json members = Json::array();
  std::ostringstream index;
  for (const Json& m : suite["members"]) {
    const std::string folder = m.value("folder", m.value("name", ""));
    if (folder.empty() || !std::filesystem::exists(dir / folder / "trials.jsonl")) continue;
    RunAnalysis r = analyse_run(dir / folder);
    attempts += r.records.size();
    failed += r.failed.size();
    for (const auto& [cls, keys] : r.by_class)
      for (const std::string& k : keys) by_class[cls].push_back(folder + "/" + k);
    if (!a.json) print_class_table(r.summary);
    if (!a.html.empty()) {
      write_analysis_page(dir / folder / "analysis.html", dir / folder, r.summary, r.failed);
      index << "<li><a href='" << html_escape(folder) << "/analysis.html'>" << html_escape(folder)
            << "</a>: " << r.failed.size() << " of " << r.records.size() << " failed</li>\n";
    }
    members.push_back(r.summary);
  }
  if (members.empty()) throw InputError(dir.string() + ": no member of the suite has run yet");
  Json all = class_summary(dir.string(), attempts, by_class, failed);
  if (a.json) {
    all["members"] = members;
    std::cout << all.dump(2) << "\n";
  } else {
    std::cout << "all members:\n";
    print_class_table(all);
  }
  if (!a.html.empty()) {
    std::ostringstream h;
    h << "<!doctype html><html><head><meta charset='utf-8'><title>Failure analysis</title>"
         "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}table{border-"
         "collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}</style></head><body>"
         "<h1>Why attempts failed: "
      << html_escape(dir.string()) << "</h1><p>" << failed << " of " << attempts
      << " attempts failed.</p><table><tr><th>class</th><th>count</th><th>share</th></tr>\n";
    for (const Json& c : all["classes"])
      h << "<tr><td>" << html_escape(c["label"].get<std::string>()) << "</td><td>" << c["count"]
        << "</td><td>" << std::lround(100.0 * c["share"].get<double>()) << "%</td></tr>\n";
    h << "</table><ul>\n" << index.str() << "</ul></body></html>\n";
    write_text_atomically(a.html, h.str());
    if (!a.json) std::cout << "wrote " << a.html << " and each member's analysis.html\n";
  }
  return 0;
}

int analyze(const AnalyzeArgs& a) {
  const std::filesystem::path dir = a.run;
  if (!std::filesystem::exists(dir / "trials.jsonl") && std::filesystem::exists(dir / "suite.json"))
    return analyze_suite(a, dir);
  const std::optional<std::filesystem::path> scenario =
      a.scenario.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scenario);
  if (!a.what_if.empty() && a.attempt.empty())
    throw InputError("--what-if replays one attempt: give --attempt N");
  const RunAnalysis run = analyse_run(dir);
  const std::vector<Json>& records = run.records;
  const std::vector<AnalysedAttempt>& failed = run.failed;
  const Json& summary = run.summary;

  if (!a.attempt.empty()) {
    const auto [job, k] = parse_attempt(a.attempt);
    const Json* rec = nullptr;
    for (const Json& r : records)
      if (r.value("job", -1) == job && r.value("attempt_in_run", 0) == k) rec = &r;
    if (rec == nullptr)
      throw InputError(dir.string() + ": no attempt " + a.attempt + " (jobs 0.." +
                       std::to_string(records.back().value("job", 0)) + ")");
    Json one = {{"attempt", attempt_key(*rec)},
                {"object", rec->value("object", "")},
                {"controller", rec->value("controller", "")},
                {"success", rec->value("success", false)},
                {"outcome", rec->value("outcome", "")}};
    const Json ev = read_evidence(dir, *rec);
    if (!rec->value("success", false)) {
      const FailureVerdict v = classify_failure(*rec, ev.is_null() ? nullptr : &ev);
      one["verdict"] = verdict_json(*rec, v);
    }
    if (!a.json) {
      std::cout << attempt_key(*rec) << ": " << rec->value("object", "") << ", "
                << rec->value("controller", "") << " -> " << rec->value("outcome", "") << "\n";
      if (one.contains("verdict")) {
        const Json& v = one["verdict"];
        std::cout << "  class: " << label_of(v["class"])
                  << "\n  evidence: " << v["detail"].get<std::string>();
        if (v["t_s"].is_number()) std::cout << " (at " << v["t_s"].get<double>() << " s)";
        std::cout << "\n  rule: ";
        for (const FailureClass& c : failure_classes())
          if (c.id == v["class"]) std::cout << c.rule << "\n";
        if (ev.is_null())
          std::cout << "  (no per-cycle evidence kept: rerun with --record all, or replay with "
                       "--what-if none)\n";
      }
    }
    if (!a.what_if.empty()) {
      std::vector<WhatIfChange> changes;
      if (a.what_if == "auto")
        changes = standard_what_ifs();
      else
        changes.push_back(parse_what_if(a.what_if));
      if (!a.json) std::cout << "what-if replays of " << attempt_key(*rec) << ":\n";
      one["what_if"] = run_what_ifs(dir, *rec, changes, scenario, a.json);
      if (a.what_if == "auto") {
        const Json* best = nullptr;
        for (const Json& e : one["what_if"])
          if (e["flips"].get<bool>() && (best == nullptr || e["size"] < (*best)["size"])) best = &e;
        one["smallest_saving_change"] = best ? (*best)["what_if"] : Json(nullptr);
        if (!a.json)
          std::cout << (best ? "smallest change that flips it: " +
                                   (*best)["what_if"].get<std::string>()
                             : std::string("no standard change flips it"))
                    << "\n";
      }
    }
    if (a.json) std::cout << one.dump(2) << "\n";
    return 0;
  }

  if (a.json) {
    Json out = summary;
    out["attempts_analysed"] = Json::array();
    for (const AnalysedAttempt& x : failed)
      out["attempts_analysed"].push_back(verdict_json(x.record, x.verdict));
    std::cout << out.dump(2) << "\n";
  } else {
    print_class_table(summary);
  }
  if (!a.html.empty()) {
    write_analysis_page(a.html, dir, summary, failed);
    if (!a.json) std::cout << "wrote " << a.html << "\n";
  }
  return 0;
}

}  // namespace

void add_analyze_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "analyze",
      "Why each failed attempt of a twin run failed, with the evidence; what-if replays");
  auto args = std::make_shared<AnalyzeArgs>();
  cmd->add_option("run", args->run, "The --out folder of a `ggtwin run` (of a suite: every member)")
      ->required();
  cmd->add_option("--attempt", args->attempt, "One attempt: job N, or J:K for clutter job J");
  cmd->add_flag("--json", args->json, "JSON on stdout");
  cmd->add_option("--html", args->html, "Write the analysis page (images in <stem>_files/)");
  cmd->add_option("--what-if", args->what_if,
                  "Replay --attempt with one change: friction=Kx, force=Kx, speed=Kx, "
                  "offset_mm=DX,DY, angle_deg=D, depth_mm=D, release_mm=H (the gripper opens "
                  "once the lift has raised the tool H mm); none (unchanged, checks the replay "
                  "is faithful); auto (a standard set, smallest first)");
  cmd->add_option("--scenario", args->scenario,
                  "The run's scenario file, where run.json's path no longer holds it");
  cmd->callback([&run, args] { run = [args] { return analyze(*args); }; });
}

}  // namespace ggtwin::cli
