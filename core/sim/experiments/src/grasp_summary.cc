#include "ggtwin/sim/grasp_summary.h"

#include <cstdio>
#include <map>
#include <set>

#include "ggtwin/wilson_interval.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

struct Tally {
  std::int64_t trials = 0, successes = 0;
  void add(bool ok) {
    ++trials;
    successes += ok ? 1 : 0;
  }
  [[nodiscard]] Json json() const {
    const RateInterval r = wilson_interval(successes, trials);
    return {{"trials", trials},
            {"successes", successes},
            {"success_rate", r.rate},
            {"ci95", {r.low, r.high}}};
  }
};

std::string sigma_key(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

std::string cell(const Json& t) {
  if (t.is_null()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%3lld/%-3lld %5.1f%% [%4.1f, %5.1f]",
                static_cast<long long>(t["successes"].get<std::int64_t>()),
                static_cast<long long>(t["trials"].get<std::int64_t>()),
                100.0 * t["success_rate"].get<double>(), 100.0 * t["ci95"][0].get<double>(),
                100.0 * t["ci95"][1].get<double>());
  return buf;
}

// A hint's kind: its text before the details (": part with object", ", after N mm").
std::string hint_kind(const std::string& hint) { return hint.substr(0, hint.find_first_of(":,")); }

}  // namespace

Json summarize_trials(const std::vector<Json>& records, const SummaryInputs& in) {
  Tally all;
  std::map<std::string, Tally> per_object, per_sigma, per_controller;
  std::map<std::string, std::map<std::string, Tally>> per_controller_sigma, per_controller_object;
  // Object set, controller, sigma: the curves of the paper's Fig. 8.
  std::map<std::string, std::map<std::string, std::map<std::string, Tally>>> per_set_ctrl_sigma;
  std::map<std::string, std::int64_t> outcomes, hint_kinds;
  double sim_time_s = 0.0, attempt_wall_s = 0.0, detect_ms = 0.0;
  std::int64_t frames = 0, detections = 0;
  std::set<std::int64_t> runs;
  for (const Json& r : records) {
    const bool ok = r.value("success", false);
    const std::string object = r.value("object", "?");
    const std::string ctrl = r.value("controller", "?");
    const std::string sigma = sigma_key(r.value("sigma", 0.0));
    all.add(ok);
    per_object[object].add(ok);
    per_sigma[sigma].add(ok);
    per_controller[ctrl].add(ok);
    per_controller_sigma[ctrl][sigma].add(ok);
    per_controller_object[ctrl][object].add(ok);
    if (r.contains("object_set"))
      per_set_ctrl_sigma[r["object_set"].get<std::string>()][ctrl][sigma].add(ok);
    if (!ok) {
      ++outcomes[r.value("outcome", "?")];
      // Each kind once per attempt: attempts with it, not hints.
      std::set<std::string> kinds;
      if (r.contains("hints"))
        for (const Json& h : r["hints"])
          if (h.is_string()) kinds.insert(hint_kind(h.get<std::string>()));
      for (const std::string& k : kinds) ++hint_kinds[k];
    }
    if (r.contains("trace")) {
      sim_time_s += r["trace"].value("sim_time_s", 0.0);
      frames += r["trace"].value("frames", 0);
      detections += r["trace"].value("detections", 0);
    }
    if (r.contains("timing")) {
      attempt_wall_s += r["timing"].value("attempt_wall_s", 0.0);
      detect_ms += r["timing"].value("detect_ms_total", 0.0);
    }
    if (r.contains("run")) runs.insert(r.value("job", std::int64_t{0}));
  }
  Json s = all.json();
  s["scenario"] = in.scenario;
  s["protocol"] = in.protocol;
  s["seed"] = in.seed;
  s["sim_time_s"] = sim_time_s;
  s["wall_time_s"] = in.wall_time_s;
  s["threads"] = in.threads;
  s["frames"] = frames;
  s["detections"] = detections;
  s["attempt_wall_s_total"] = attempt_wall_s;
  s["detect_ms_total"] = detect_ms;
  if (!runs.empty()) s["runs"] = runs.size();
  for (const auto& [k, t] : per_object) s["per_object"][k] = t.json();
  for (const auto& [k, t] : per_sigma) s["per_sigma"][k] = t.json();
  for (const auto& [k, t] : per_controller) s["per_controller"][k] = t.json();
  for (const auto& [c, m] : per_controller_sigma)
    for (const auto& [k, t] : m) s["per_controller_sigma"][c][k] = t.json();
  for (const auto& [c, m] : per_controller_object)
    for (const auto& [k, t] : m) s["per_controller_object"][c][k] = t.json();
  for (const auto& [set, m] : per_set_ctrl_sigma)
    for (const auto& [c, by_sigma] : m)
      for (const auto& [k, t] : by_sigma) s["per_set_controller_sigma"][set][c][k] = t.json();
  s["failure_outcomes"] = Json::object();
  for (const auto& [k, n] : outcomes) s["failure_outcomes"][k] = n;
  s["failure_hints"] = Json::object();
  for (const auto& [k, n] : hint_kinds) s["failure_hints"][k] = n;
  return s;
}

void print_trial_table(const Json& s, std::ostream& out) {
  if (!s.contains("per_controller")) {
    out << "no attempts\n";
    return;
  }
  std::vector<std::string> ctrls;
  for (const auto& [c, t] : s["per_controller"].items()) ctrls.push_back(c);
  const bool by_sigma = s.value("protocol", "") == "kinematic_error";
  const Json& rows = by_sigma ? s["per_controller_sigma"] : s["per_controller_object"];
  std::set<std::string> keys;
  for (const auto& c : ctrls)
    for (const auto& [k, t] : rows[c].items()) keys.insert(k);
  char buf[128];
  out << s.value("scenario", "") << " (" << s.value("protocol", "")
      << "): success, % and 95 % interval\n";
  std::snprintf(buf, sizeof buf, "%-22s", by_sigma ? "sigma" : "object");
  out << buf;
  for (const auto& c : ctrls) {
    std::snprintf(buf, sizeof buf, " | %-27s", c.c_str());
    out << buf;
  }
  out << "\n" << std::string(22 + 30 * ctrls.size(), '-') << "\n";
  auto row = [&](const std::string& label, auto get) {
    std::snprintf(buf, sizeof buf, "%-22s", label.c_str());
    out << buf;
    for (const auto& c : ctrls) {
      std::snprintf(buf, sizeof buf, " | %-27s", cell(get(c)).c_str());
      out << buf;
    }
    out << "\n";
  };
  for (const auto& k : keys)
    row(k, [&](const std::string& c) { return rows[c].contains(k) ? rows[c][k] : Json(); });
  out << std::string(22 + 30 * ctrls.size(), '-') << "\n";
  row("all", [&](const std::string& c) { return s["per_controller"][c]; });
}

}  // namespace ggtwin::sim
