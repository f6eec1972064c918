#include "run_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "ggtwin/rate_comparison.h"
#include "ggtwin/wilson_interval.h"
#include "html_text.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

std::string sigma_text(const Json& r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", r.value("sigma", 0.0));
  return buf;
}

// The groups an attempt counts in: all, its controller (and sigma, where the runs have
// several), its controller and object.
std::vector<std::string> groups_of(const Json& r, bool several_sigmas) {
  const std::string ctrl = r.value("controller", "?");
  std::vector<std::string> g{"all", ctrl};
  if (several_sigmas) g.push_back(ctrl + " sigma " + sigma_text(r));
  g.push_back(ctrl + "/" + r.value("object", "?"));
  return g;
}

struct GroupTally {
  std::int64_t a_successes = 0, a_trials = 0, b_successes = 0, b_trials = 0;
  PairedOutcomes paired;
};

Json tally_json(std::int64_t s, std::int64_t n) {
  const RateInterval ci = wilson_interval(s, n);
  return {{"successes", s}, {"trials", n}, {"rate", ci.rate}, {"ci95", {ci.low, ci.high}}};
}

Json run_json(const RunRecords& r) {
  std::int64_t s = 0;
  std::set<std::string> scenarios;
  for (const Json& t : r.trials) {
    s += t.value("success", false) ? 1 : 0;
    scenarios.insert(t.value("scenario", ""));
  }
  Json j = tally_json(s, static_cast<std::int64_t>(r.trials.size()));
  j["label"] = r.label;
  j["scenarios"] = scenarios;
  return j;
}

// Mean time per detector stage and per attempt, ms.
Json timing_json(const RunRecords& r) {
  std::map<std::string, double> total;
  double attempt_s = 0.0, detections = 0.0;
  for (const Json& t : r.trials) {
    if (!t.contains("timing")) continue;
    const Json& tm = t["timing"];
    attempt_s += tm.value("attempt_wall_s", 0.0);
    if (tm.contains("detect_ms_by_stage"))
      for (const auto& [k, v] : tm["detect_ms_by_stage"].items()) total[k] += v.get<double>();
    if (t.contains("trace")) detections += t["trace"].value("detections", 0.0);
  }
  Json j = Json::object();
  const double n = std::max<double>(1.0, static_cast<double>(r.trials.size()));
  j["attempt_wall_s_mean"] = attempt_s / n;
  j["detections"] = detections;
  Json stages = Json::object();
  for (const auto& [k, v] : total) stages[k] = detections > 0 ? v / detections : 0.0;
  j["detect_ms_per_detection"] = stages;
  return j;
}

}  // namespace

std::string attempt_pair_key(const Json& r) {
  return r.value("protocol", "") + "|" + r.value("object_set", "") + "|" + r.value("object", "") +
         "|" + r.value("controller", "") + "|" + sigma_text(r) + "|" +
         std::to_string(r.value("attempt", -1));
}

double median_or_nan(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

Json compare_runs(const RunRecords& a, const RunRecords& b) {
  std::set<double> sigmas;
  for (const auto* run : {&a, &b})
    for (const Json& t : run->trials) sigmas.insert(t.value("sigma", 0.0));
  const bool several_sigmas = sigmas.size() > 1;

  std::map<std::string, const Json*> b_by_key;
  for (const Json& t : b.trials) b_by_key.emplace(attempt_pair_key(t), &t);

  std::map<std::string, GroupTally> tallies;
  std::vector<std::string> order;  // groups in first-seen order, "all" first
  auto group = [&](const std::string& g) -> GroupTally& {
    if (!tallies.count(g)) order.push_back(g);
    return tallies[g];
  };
  std::map<std::string, std::map<std::string, std::int64_t>> outcomes;
  std::vector<double> d_position_mm, d_angle_deg, d_width_mm, d_quality;
  std::int64_t pairs = 0;
  for (const Json& ta : a.trials) {
    const auto it = b_by_key.find(attempt_pair_key(ta));
    const bool sa = ta.value("success", false);
    for (const std::string& g : groups_of(ta, several_sigmas)) {
      GroupTally& t = group(g);
      t.a_trials += 1;
      t.a_successes += sa ? 1 : 0;
      if (it == b_by_key.end()) continue;
      const bool sb = it->second->value("success", false);
      (sa && sb ? t.paired.both : sa ? t.paired.only_a : sb ? t.paired.only_b : t.paired.neither)++;
    }
    if (it == b_by_key.end()) continue;
    const Json& tb = *it->second;
    ++pairs;
    outcomes[ta.value("outcome", "?")][tb.value("outcome", "?")]++;
    if (ta.contains("grasp") && tb.contains("grasp") && ta["grasp"].contains("position_m") &&
        tb["grasp"].contains("position_m")) {
      const Json &ga = ta["grasp"], &gb = tb["grasp"];
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = gb["position_m"][k].get<double>() - ga["position_m"][k].get<double>();
        d2 += d * d;
      }
      d_position_mm.push_back(1000.0 * std::sqrt(d2));
      // A parallel-jaw grasp is the same under a half turn.
      const double da =
          std::remainder(gb.value("angle_rad", 0.0) - ga.value("angle_rad", 0.0), std::numbers::pi);
      d_angle_deg.push_back(std::abs(da) * 180.0 / std::numbers::pi);
      d_width_mm.push_back(1000.0 * (gb.value("width_m", 0.0) - ga.value("width_m", 0.0)));
      d_quality.push_back(gb.value("quality", 0.0) - ga.value("quality", 0.0));
    }
  }
  for (const Json& tb : b.trials) {
    for (const std::string& g : groups_of(tb, several_sigmas)) {
      GroupTally& t = group(g);
      t.b_trials += 1;
      t.b_successes += tb.value("success", false) ? 1 : 0;
    }
  }

  Json groups = Json::array();
  for (const std::string& g : order) {
    const GroupTally& t = tallies[g];
    Json j{{"group", g}};
    const std::int64_t n = t.paired.pairs();
    if (n > 0) {
      // Only the paired attempts: the design is then the same on both sides.
      j["a"] = tally_json(t.paired.both + t.paired.only_a, n);
      j["b"] = tally_json(t.paired.both + t.paired.only_b, n);
      j["paired"] = {{"pairs", n},
                     {"both", t.paired.both},
                     {"only_a", t.paired.only_a},
                     {"only_b", t.paired.only_b},
                     {"neither", t.paired.neither}};
      const RateDifference d = newcombe_paired_difference(t.paired);
      j["difference"] = {
          {"b_minus_a", d.difference}, {"ci95", {d.low, d.high}}, {"method", "newcombe_paired"}};
      j["test"] = "mcnemar_exact";
      j["p"] = mcnemar_exact_p(t.paired.only_a, t.paired.only_b);
    } else {
      j["a"] = tally_json(t.a_successes, t.a_trials);
      j["b"] = tally_json(t.b_successes, t.b_trials);
      if (t.a_trials > 0 && t.b_trials > 0) {
        const RateDifference d =
            newcombe_unpaired_difference(t.a_successes, t.a_trials, t.b_successes, t.b_trials);
        j["difference"] = {{"b_minus_a", d.difference},
                           {"ci95", {d.low, d.high}},
                           {"method", "newcombe_unpaired"}};
        j["test"] = "fisher_exact";
        j["p"] = fisher_exact_p(t.a_successes, t.a_trials, t.b_successes, t.b_trials);
      }
    }
    groups.push_back(std::move(j));
  }
  Json detector = {{"pairs", d_position_mm.size()},
                   {"position_mm_median", median_or_nan(d_position_mm)},
                   {"angle_deg_median", median_or_nan(d_angle_deg)},
                   {"width_mm_median", median_or_nan(d_width_mm)},
                   {"quality_median", median_or_nan(d_quality)}};
  for (const char* k :
       {"position_mm_median", "angle_deg_median", "width_mm_median", "quality_median"})
    if (std::isnan(detector[k].get<double>())) detector[k] = nullptr;
  return {{"a", run_json(a)},
          {"b", run_json(b)},
          {"pairs", pairs},
          {"groups", groups},
          {"outcomes", outcomes},
          {"detector", detector},
          {"timing", {{"a", timing_json(a)}, {"b", timing_json(b)}}}};
}

namespace {

std::string count_text(const Json& t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%lld/%lld (%.1f %%)",
                static_cast<long long>(t["successes"].get<std::int64_t>()),
                static_cast<long long>(t["trials"].get<std::int64_t>()),
                100.0 * t["rate"].get<double>());
  return buf;
}

std::string difference_text(const Json& g) {
  if (!g.contains("difference")) return "";
  const Json& d = g["difference"];
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.1f [%+.1f, %+.1f]", 100.0 * d["b_minus_a"].get<double>(),
                100.0 * d["ci95"][0].get<double>(), 100.0 * d["ci95"][1].get<double>());
  return buf;
}

std::string p_text(const Json& g) {
  if (!g.contains("p")) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g (%s)", g["p"].get<double>(),
                g["test"].get<std::string>() == "mcnemar_exact" ? "McNemar" : "Fisher");
  return buf;
}

}  // namespace

void print_comparison(const Json& c, std::ostream& out) {
  out << "A: " << c["a"]["label"].get<std::string>() << "  " << count_text(c["a"]) << "\n"
      << "B: " << c["b"]["label"].get<std::string>() << "  " << count_text(c["b"]) << "\n"
      << c["pairs"].get<std::int64_t>()
      << " paired attempts (same protocol, object, controller, sigma and attempt)\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %-18s %-18s %-26s %s\n", "group", "A", "B",
                "B - A, points [95 %]", "p (exact test)");
  out << line;
  for (const Json& g : c["groups"]) {
    std::snprintf(line, sizeof line, "%-32s %-18s %-18s %-26s %s\n",
                  g["group"].get<std::string>().c_str(), count_text(g["a"]).c_str(),
                  count_text(g["b"]).c_str(), difference_text(g).c_str(), p_text(g).c_str());
    out << line;
  }
  if (c["pairs"].get<std::int64_t>() > 0) {
    out << "\noutcomes of paired attempts (rows: A, columns: B)\n";
    std::set<std::string> cols;
    for (const auto& [ra, row] : c["outcomes"].items())
      for (const auto& [rb, n] : row.items()) cols.insert(rb);
    std::snprintf(line, sizeof line, "%-34s", "");
    out << line;
    for (const std::string& col : cols) {
      std::snprintf(line, sizeof line, " %20.20s", col.c_str());
      out << line;
    }
    out << "\n";
    for (const auto& [ra, row] : c["outcomes"].items()) {
      std::snprintf(line, sizeof line, "%-34.34s", ra.c_str());
      out << line;
      for (const std::string& col : cols) {
        std::snprintf(line, sizeof line, " %20lld",
                      static_cast<long long>(row.value(col, std::int64_t{0})));
        out << line;
      }
      out << "\n";
    }
    const Json& d = c["detector"];
    if (d["pairs"].get<std::int64_t>() > 0) {
      std::snprintf(line, sizeof line,
                    "\ndetector, %lld paired grasps (B - A, medians): position %.1f mm apart, "
                    "angle %.1f deg, width %+.1f mm, quality %+.3f\n",
                    static_cast<long long>(d["pairs"].get<std::int64_t>()),
                    d["position_mm_median"].get<double>(), d["angle_deg_median"].get<double>(),
                    d["width_mm_median"].get<double>(), d["quality_median"].get<double>());
      out << line;
    }
  }
  out << "\ntime per detection, ms (A / B):";
  const Json &ta = c["timing"]["a"]["detect_ms_per_detection"],
             &tb = c["timing"]["b"]["detect_ms_per_detection"];
  for (const auto& [k, v] : ta.items()) {
    std::snprintf(line, sizeof line, " %s %.2f / %.2f;", k.c_str(), v.get<double>(),
                  tb.value(k, 0.0));
    out << line;
  }
  std::snprintf(line, sizeof line, " attempt wall %.2f / %.2f s\n",
                c["timing"]["a"]["attempt_wall_s_mean"].get<double>(),
                c["timing"]["b"]["attempt_wall_s_mean"].get<double>());
  out << line;
}

std::string comparison_html(const Json& c) {
  std::ostringstream h;
  h << "<!doctype html><meta charset=\"utf-8\"><title>ggtwin compare</title>"
       "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}td:first-child{text-align:"
       "left}.bar{display:inline-block;height:10px;background:#4a7}.low{color:#a33}</style>";
  h << "<h1>A/B comparison</h1><p>A: " << html_escape(c["a"]["label"].get<std::string>()) << " "
    << count_text(c["a"]) << "<br>B: " << html_escape(c["b"]["label"].get<std::string>()) << " "
    << count_text(c["b"]) << "<br>" << c["pairs"].get<std::int64_t>()
    << " paired attempts</p><table><tr><th>group</th><th>A</th><th>B</th>"
       "<th>B &minus; A, points [95 %]</th><th>p (exact)</th><th>A rate</th><th>B rate</th></tr>";
  for (const Json& g : c["groups"]) {
    const bool significant = g.contains("p") && g["p"].get<double>() < 0.05;
    h << "<tr><td>" << html_escape(g["group"].get<std::string>()) << "</td><td>"
      << count_text(g["a"]) << "</td><td>" << count_text(g["b"]) << "</td><td"
      << (significant ? " class=\"low\"" : "") << ">" << difference_text(g) << "</td><td>"
      << p_text(g) << "</td>";
    for (const char* side : {"a", "b"})
      h << "<td><span class=\"bar\" style=\"width:"
        << std::lround(100.0 * g[side]["rate"].get<double>()) << "px\"></span></td>";
    h << "</tr>";
  }
  h << "</table>";
  if (c["pairs"].get<std::int64_t>() > 0) {
    h << "<h2>Outcomes of paired attempts</h2><table><tr><th>A \\ B</th>";
    std::set<std::string> cols;
    for (const auto& [ra, row] : c["outcomes"].items())
      for (const auto& [rb, n] : row.items()) cols.insert(rb);
    for (const std::string& col : cols) h << "<th>" << html_escape(col) << "</th>";
    h << "</tr>";
    for (const auto& [ra, row] : c["outcomes"].items()) {
      h << "<tr><td>" << html_escape(ra) << "</td>";
      for (const std::string& col : cols) h << "<td>" << row.value(col, std::int64_t{0}) << "</td>";
      h << "</tr>";
    }
    h << "</table>";
  }
  h << "<h2>Timing</h2><pre>" << html_escape(c["timing"].dump(2)) << "</pre>";
  return h.str();
}

}  // namespace ggtwin::cli
