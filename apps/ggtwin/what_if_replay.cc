#include "what_if_replay.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/scenario.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

const char* const kForms =
    "friction=Kx, force=Kx, speed=Kx, offset_mm=DX,DY, angle_deg=D, depth_mm=D, release_mm=H, "
    "none or auto";

double number(const std::string& text, const std::string& spec) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError("--what-if " + spec + ": '" + text + "' is not a number (forms: " + kForms +
                     ")");
  return v;
}

double factor(std::string text, const std::string& spec) {
  if (!text.empty() && text.back() == 'x') text.pop_back();
  const double k = number(text, spec);
  if (k <= 0.0 || k > 10.0)
    throw InputError("--what-if " + spec + ": the factor must lie in (0, 10]");
  return k;
}

Json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": missing (not the --out folder of a twin run?)");
  Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(file.string() + ": not JSON");
  return j;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out;
}

}  // namespace

WhatIfChange parse_what_if(const std::string& spec) {
  WhatIfChange w;
  w.spec = spec;
  if (spec == "none") return w;
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos)
    throw InputError("--what-if '" + spec + "': expected KEY=VALUE (forms: " + kForms + ")");
  const std::string key = spec.substr(0, eq), value = spec.substr(eq + 1);
  if (key == "friction") {
    w.change.friction_scale = factor(value, spec);
    w.size = std::abs(std::log2(w.change.friction_scale));
  } else if (key == "force") {
    w.change.force_scale = factor(value, spec);
    w.size = std::abs(std::log2(w.change.force_scale));
  } else if (key == "speed") {
    w.change.speed_scale = factor(value, spec);
    w.size = std::abs(std::log2(w.change.speed_scale));
  } else if (key == "offset_mm") {
    const std::size_t comma = value.find(',');
    if (comma == std::string::npos)
      throw InputError("--what-if " + spec + ": offset_mm takes DX,DY (millimetres, base frame)");
    w.change.offset_x_m = 1e-3 * number(value.substr(0, comma), spec);
    w.change.offset_y_m = 1e-3 * number(value.substr(comma + 1), spec);
    w.size = 100.0 * std::hypot(w.change.offset_x_m, w.change.offset_y_m);  // 10 mm: 1
  } else if (key == "angle_deg") {
    w.change.angle_rad = number(value, spec) * std::numbers::pi / 180.0;
    w.size = std::abs(number(value, spec)) / 30.0;
  } else if (key == "depth_mm") {
    w.change.depth_m = 1e-3 * number(value, spec);
    w.size = std::abs(number(value, spec)) / 10.0;
  } else if (key == "release_mm") {
    // Not a nudge but an event, so no size: the standard set never includes it.
    w.change.release_lift_m = 1e-3 * number(value, spec);
    if (!(w.change.release_lift_m > 0.0))
      throw InputError("--what-if " + spec + ": release_mm takes the lift height (mm, > 0)");
  } else {
    throw InputError("--what-if '" + spec + "': unknown factor '" + key + "' (forms: " + kForms +
                     ")");
  }
  return w;
}

std::vector<WhatIfChange> standard_what_ifs() {
  std::vector<WhatIfChange> out;
  for (const char* s :
       {"offset_mm=5,0", "offset_mm=-5,0", "offset_mm=0,5", "offset_mm=0,-5", "angle_deg=15",
        "angle_deg=-15", "depth_mm=5", "depth_mm=-5", "friction=1.5x", "force=2x", "speed=0.5x",
        "friction=2x", "offset_mm=10,0", "offset_mm=-10,0", "offset_mm=0,10", "offset_mm=0,-10"})
    out.push_back(parse_what_if(s));
  std::stable_sort(out.begin(), out.end(),
                   [](const WhatIfChange& a, const WhatIfChange& b) { return a.size < b.size; });
  return out;
}

Json replay_comparable(const Json& record) {
  Json r = record;
  r.erase("timing");
  r.erase("what_if");
  return r;
}

namespace {

std::filesystem::path scenario_of(const std::filesystem::path& run_dir, const Json& run,
                                  const std::optional<std::filesystem::path>& scenario_file) {
  const std::filesystem::path file =
      scenario_file ? *scenario_file
                    : std::filesystem::path(run.value("scenario_file", std::string{}));
  if (file.empty() || !std::filesystem::exists(file))
    throw InputError(file.string() + ": the scenario of " + run_dir.string() +
                     " is not there (give --scenario FILE)");
  return file;
}

Json run_record(const std::filesystem::path& run_dir) {
  if (std::filesystem::exists(run_dir / "what_if.json"))
    throw InputError(run_dir.string() +
                     " is itself a what-if replay (what_if.json): replay the original run, whose "
                     "plan it shares");
  Json run = read_json(run_dir / "run.json");
  if (!run.is_object() || !run.contains("seed") || !run["seed"].is_number_unsigned() ||
      !run.contains("trials") || !run["trials"].is_number_integer() || !run.contains("objects") ||
      !run["objects"].is_array())
    throw InputError((run_dir / "run.json").string() +
                     ": not a twin run's plan (seed, trials, objects)");
  return run;
}

}  // namespace

ReplaySource::ReplaySource(const std::filesystem::path& run_dir,
                           const std::optional<std::filesystem::path>& scenario_file)
    : run_dir_(run_dir),
      run_(run_record(run_dir)),
      scenario_file_(scenario_of(run_dir, run_, scenario_file)),
      scenario_(load_scenario(scenario_file_)),
      registry_(PluginRegistry::discover()) {
  check_plugins_available(scenario_, registry_);
  plan_.seed = run_["seed"].get<std::uint64_t>();
  plan_.trials = run_["trials"].get<std::int64_t>();
  for (const Json& name : run_["objects"]) {
    const std::string n = name.is_string() ? name.get<std::string>() : std::string{};
    plan_.objects.push_back(n.substr(n.find('/') + 1));
  }
  plan_.threads = 1;
  plan_.evidence = EvidenceRecording::all;
}

Replay ReplaySource::replay(const Json& record, const WhatIfChange& change) const {
  if (!record.contains("job") || !record["job"].is_number_integer())
    throw InputError(run_dir_.string() + ": a record without its job cannot be replayed");
  RunOptions o = plan_;
  o.only_job = record["job"].get<std::int64_t>();
  o.what_if_attempt = record.value("attempt_in_run", 0);
  o.what_if = change.change;
  o.out_dir = run_dir_ / "what_if" / (attempt_key(record) + "_" + slug(change.spec));
  std::filesystem::remove_all(o.out_dir);
  std::ostringstream sink;  // the replay's table says nothing the caller wants
  run_scenario(scenario_, registry_, o, sink);
  write_text_atomically(
      o.out_dir / "what_if.json",
      Json{{"what_if", change.spec}, {"of", run_dir_.string()}, {"attempt", attempt_key(record)}}
              .dump(2) +
          "\n");
  Json a = run_, b = read_json(o.out_dir / "run.json");
  a.erase("scenario_file");
  b.erase("scenario_file");
  if (a != b)
    throw InputError(scenario_file_.string() + " no longer plans the run in " + run_dir_.string() +
                     " (its objects, controllers, sigmas or jobs changed); a replay would not be "
                     "the same attempt");
  for (Json& r : read_trial_records(o.out_dir / "trials.jsonl"))
    if (r.value("attempt_in_run", 0) == o.what_if_attempt) return {std::move(r), o.out_dir};
  throw InputError(o.out_dir.string() + ": the replay did not reach attempt " +
                   std::to_string(o.what_if_attempt) + " of its job");
}

}  // namespace ggtwin::cli
