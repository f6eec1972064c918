// `ggtwin report DIR`: an HTML page of a grasp experiment's results (DIR/trials.jsonl):
// the Table II-style table, a Fig. 8-style plot of success against the kinematic
// error sigma (open vs closed loop, 95 % intervals) as SVG, the failure outcomes, and
// each failed attempt's depth frame with the chosen grasp drawn and a link to its 3-D
// replay where its evidence was kept (replay_export.h). For a suite's folder
// (DIR/suite.json): a page per member and one page over them (suite_report.h).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "commands.h"
#include "failure_classes.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/error.h"
#include "ggtwin/npy.h"
#include "ggtwin/sim/grasp_summary.h"
#include "grasp_overlay.h"
#include "html_text.h"
#include "replay_export.h"
#include "suite_report.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

std::string pct(const Json& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%lld/%lld &nbsp; %.1f %% &nbsp; [%.1f, %.1f]",
                static_cast<long long>(t["successes"].get<std::int64_t>()),
                static_cast<long long>(t["trials"].get<std::int64_t>()),
                100 * t["success_rate"].get<double>(), 100 * t["ci95"][0].get<double>(),
                100 * t["ci95"][1].get<double>());
  return buf;
}

std::string table_html(const Json& s) {
  const bool by_sigma = s.value("protocol", "") == "kinematic_error";
  const Json& rows = by_sigma ? s["per_controller_sigma"] : s["per_controller_object"];
  std::vector<std::string> ctrls;
  for (const auto& [c, t] : s["per_controller"].items()) ctrls.push_back(c);
  std::map<std::string, int> keys;
  for (const auto& c : ctrls)
    for (const auto& [k, t] : rows[c].items()) keys[k] = 1;
  std::ostringstream h;
  h << "<table><tr><th>" << (by_sigma ? "&sigma;" : "object") << "</th>";
  for (const auto& c : ctrls) h << "<th>" << html_escape(c) << "</th>";
  h << "</tr>\n";
  for (const auto& [k, one] : keys) {
    h << "<tr><td>" << html_escape(k) << "</td>";
    for (const auto& c : ctrls)
      h << "<td>" << (rows[c].contains(k) ? pct(rows[c][k]) : "&ndash;") << "</td>";
    h << "</tr>\n";
  }
  h << "<tr class=all><td>all</td>";
  for (const auto& c : ctrls) h << "<td>" << pct(s["per_controller"][c]) << "</td>";
  h << "</tr></table>\n";
  return h.str();
}

// Success rate against sigma, one polyline per controller and object set (the paper's
// Fig. 8), 95 % intervals as bars, and the paper's figures at sigma = 0.15 as rings.
std::string sigma_plot_svg(const Json& s) {
  std::vector<std::pair<std::string, Json>> curves;  // label, sigma -> tally
  if (s.contains("per_set_controller_sigma") && s["per_set_controller_sigma"].size() > 1) {
    for (const auto& [set, m] : s["per_set_controller_sigma"].items())
      for (const auto& [c, by_sigma] : m.items()) curves.emplace_back(c + " " + set, by_sigma);
  } else {
    for (const auto& [c, m] : s["per_controller_sigma"].items()) curves.emplace_back(c, m);
  }
  const int W = 600, H = 340, L = 60, R = 220, T = 20, B = 50;
  double max_sigma = 0.0;
  for (const auto& [label, m] : curves)
    for (const auto& [k, t] : m.items()) max_sigma = std::max(max_sigma, std::stod(k));
  if (max_sigma <= 0.0) max_sigma = 0.15;
  auto X = [&](double sigma) { return L + (W - L - R) * sigma / max_sigma; };
  auto Y = [&](double rate) { return T + (H - T - B) * (1.0 - rate); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double r = i / 5.0;
    o << "<line x1='" << L << "' x2='" << W - R << "' y1='" << Y(r) << "' y2='" << Y(r)
      << "' stroke='#ddd'/><text x='" << L - 8 << "' y='" << Y(r) + 4 << "' text-anchor='end'>"
      << 20 * i << "</text>\n";
  }
  for (int i = 0; i <= 3; ++i) {
    const double sg = max_sigma * i / 3.0;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.2f", sg);
    o << "<text x='" << X(sg) << "' y='" << H - B + 18 << "' text-anchor='middle'>" << buf
      << "</text>\n";
  }
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 10
    << "' text-anchor='middle'>kinematic error &#963;</text>\n"
    << "<text x='14' y='" << (T + H - B) / 2 << "' transform='rotate(-90 14 " << (T + H - B) / 2
    << ")' text-anchor='middle'>grasp success (%)</text>\n"
    << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
    << "' fill='none' stroke='#333'/>\n";
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  int ci = 0;
  for (const auto& [label, m] : curves) {
    const char* col = colours[ci % 6];
    std::vector<std::pair<double, Json>> pts;
    for (const auto& [k, t] : m.items()) pts.emplace_back(std::stod(k), t);
    std::sort(pts.begin(), pts.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    o << "<polyline fill='none' stroke='" << col << "' stroke-width='2' points='";
    for (const auto& [sg, t] : pts) o << X(sg) << "," << Y(t["success_rate"].get<double>()) << " ";
    o << "'/>\n";
    for (const auto& [sg, t] : pts) {
      const double x = X(sg);
      o << "<line x1='" << x << "' x2='" << x << "' y1='" << Y(t["ci95"][0].get<double>())
        << "' y2='" << Y(t["ci95"][1].get<double>()) << "' stroke='" << col << "'/>"
        << "<circle cx='" << x << "' cy='" << Y(t["success_rate"].get<double>()) << "' r='4' fill='"
        << col << "'/>\n";
    }
    o << "<line x1='" << W - R + 12 << "' x2='" << W - R + 32 << "' y1='" << T + 14 + 18 * ci
      << "' y2='" << T + 14 + 18 * ci << "' stroke='" << col << "' stroke-width='2'/><text x='"
      << W - R + 38 << "' y='" << T + 18 + 18 * ci << "'>" << html_escape(label) << "</text>\n";
    ++ci;
  }
  if (max_sigma >= 0.15 - 1e-9) {
    // Sec. VI-D at sigma = 0.15: open loop 38 % (worst case), closed loop 68 % on the
    // adversarial set and 73 % on the household set.
    for (const double rate : {0.38, 0.68, 0.73})
      o << "<circle cx='" << X(0.15) << "' cy='" << Y(rate)
        << "' r='7' fill='none' stroke='#333' stroke-width='1.5'/>\n";
    o << "<circle cx='" << W - R + 22 << "' cy='" << T + 10 + 18 * ci
      << "' r='6' fill='none' stroke='#333' stroke-width='1.5'/><text x='" << W - R + 38 << "' y='"
      << T + 14 + 18 * ci << "'>paper, &#963; = 0.15</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

int run_report(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": not a folder");
  if (std::filesystem::exists(dir / "suite.json")) return write_suite_report(dir, run_report);
  const std::vector<Json> trials = read_trial_records(dir / "trials.jsonl");
  sim::SummaryInputs in;
  in.scenario = trials.front().value("scenario", "");
  in.protocol = trials.front().value("protocol", "");
  if (std::ifstream sf(dir / "summary.json"); sf) {
    const Json old = Json::parse(sf, nullptr, false);
    if (!old.is_discarded()) {
      in.wall_time_s = old.value("wall_time_s", 0.0);
      in.seed = old.value("seed", std::uint64_t{0});
      in.threads = old.value("threads", 1);
    }
  }
  const Json s = sim::summarize_trials(trials, in);
  const auto img_dir = dir / "report";
  std::filesystem::create_directories(img_dir);
  const std::string svg = sigma_plot_svg(s);
  write_text_atomically(img_dir / "success_vs_sigma.svg", svg);

  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>ggtwin: "
    << html_escape(in.scenario)
    << "</title><style>body{font-family:sans-serif;margin:2em;max-width:1200px}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
       "tr.all "
       "td{font-weight:bold}.fail{display:inline-block;width:330px;margin:6px;vertical-align:top;"
       "font-size:12px}.fail img{width:320px}</style></head><body>\n";
  h << "<h1>" << html_escape(in.scenario) << " &mdash; " << html_escape(in.protocol) << "</h1>\n";
  h << "<p>" << s["successes"] << " of " << s["trials"] << " attempts succeeded (" << pct(s)
    << "); " << s["sim_time_s"].get<double>() << " s simulated";
  if (in.wall_time_s > 0)
    h << " in " << in.wall_time_s << " s wall on " << in.threads << " thread(s)";
  h << ". Success counts, % and 95 % Wilson intervals.</p>\n" << table_html(s);
  h << "<h2>Success against kinematic error (Fig. 8 style)</h2>\n<img "
       "src='report/success_vs_sigma.svg' alt='success vs sigma'>\n";
  h << "<h2>Why attempts failed</h2>\n<table><tr><th>outcome</th><th>attempts</th></tr>\n";
  for (const auto& [k, n] : s["failure_outcomes"].items())
    h << "<tr><td>" << html_escape(k) << "</td><td>" << n << "</td></tr>\n";
  h << "</table>\n";
  if (s.contains("failure_hints") && !s["failure_hints"].empty()) {
    h << "<h2>What the physics says of them</h2>\n<table><tr><th>hint</th><th>failed attempts "
         "with it</th></tr>\n";
    for (const auto& [k, n] : s["failure_hints"].items())
      h << "<tr><td>" << html_escape(k) << "</td><td>" << n << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Failed attempts</h2>\n";
  ReplayExport replays(dir / "report");
  if (!replays.available())
    h << "<p>No 3-D replays: " << html_escape(replays.why_not()) << ".</p>\n";
  int shown = 0, replayed = 0;
  std::string held_replays;  // attempts that succeeded but kept their evidence (--record all)
  for (const Json& t : trials) {
    if (t.value("success", true)) {
      const std::string link =
          replays.write(t, read_evidence(dir, t),
                        attempt_key(t) + " " + t.value("object", "") + " (held)", "", -1.0, "");
      if (!link.empty()) {
        held_replays += " <a href='" + link + "'>" + html_escape(attempt_key(t)) + "</a>";
        ++replayed;
      }
      continue;
    }
    std::string caption = t.value("object", "") + " " + t.value("controller", "") +
                          " s=" + std::to_string(t.value("sigma", 0.0)).substr(0, 4) + " #" +
                          std::to_string(t.value("attempt", 0));
    std::string hints;
    if (t.contains("hints"))
      for (const auto& x : t["hints"]) hints += (hints.empty() ? "" : "; ") + x.get<std::string>();
    h << "<div class=fail>";
    std::string frame;
    if (const auto d = read_decision_frame(dir, t)) {
      const auto g = decision_grasp_px(t);
      const std::string png = attempt_key(t) + ".png";
      write_depth_with_grasp(img_dir / png, *d, g ? &*g : nullptr, caption);
      h << "<img src='report/" << png << "'><br>";
      frame = "../" + png;
    }
    h << "<b>" << html_escape(caption) << "</b><br>" << html_escape(t.value("outcome", ""));
    // The root cause by the analysis' rules, linked to its evidence where the page is there.
    const nlohmann::json ev = read_evidence(dir, t);
    const FailureVerdict v = classify_failure(t, ev.is_null() ? nullptr : &ev);
    std::string cause;
    for (const FailureClass& c : failure_classes())
      if (c.id == v.cls) {
        h << "<br>cause: <b>" << html_escape(c.label) << "</b>: " << html_escape(v.detail);
        cause = c.label + ": " + v.detail;
      }
    if (const std::string link = replays.write(t, ev, caption, cause, v.t_s, frame);
        !link.empty()) {
      h << " (<a href='" << link << "'>3-D replay</a>)";
      ++replayed;
    }
    if (std::filesystem::exists(dir / "analysis.html"))
      h << " (<a href='analysis.html#" << attempt_key(t) << "'>evidence</a>)";
    if (!hints.empty()) h << "<br><i>" << html_escape(hints) << "</i>";
    h << "</div>\n";
    ++shown;
  }
  if (shown == 0) h << "<p>None.</p>\n";
  if (!held_replays.empty())
    h << "<h2>Replays of held attempts</h2>\n<p>" << held_replays << "</p>\n";
  h << "</body></html>\n";
  write_text_atomically(dir / "report.html", h.str());
  std::cout << "wrote " << (dir / "report.html").string() << " (" << trials.size() << " attempts, "
            << shown << " failures shown, " << replayed << " 3-D replays)\n";
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("report", "HTML page of a grasp experiment's results");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "The --out folder of a `ggtwin run` (a scenario or a suite)")
      ->required();
  cmd->callback([&run, dir] { run = [dir] { return run_report(*dir); }; });
}

}  // namespace ggtwin::cli
