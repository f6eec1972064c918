#include "analysis_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "ggtwin/atomic_file.h"
#include "grasp_overlay.h"
#include "html_text.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

std::string f2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

struct Line {
  std::string label, colour;
  std::function<double(std::size_t)> y;  // NaN: gap
};

double value_or_nan(const Json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

}  // namespace

std::string timeline_svg(const Json& ev, double decisive_t_s) {
  const Json& s = ev.at("series");
  const Json& t = s.at("t_s");
  const std::size_t n = t.size();
  if (n < 2) return "<p>(too few cycles to plot)</p>";
  const double t0 = t.front().get<double>(), t1 = std::max(t.back().get<double>(), t0 + 1e-3);
  constexpr int kW = 760, kLeft = 60, kRight = 10, kPanelH = 100, kGap = 22;
  const auto col = [&s](const char* key) {
    return [&s, key](std::size_t i) { return value_or_nan(s[key][i]); };
  };
  const auto elem = [&s](const char* key, std::size_t k, double scale) {
    return [&s, key, k, scale](std::size_t i) {
      const Json& v = s[key][i];
      return v.is_array() ? scale * v[k].get<double>() : std::nan("");
    };
  };
  const auto scaled = [&s](const char* key, double scale) {
    return [&s, key, scale](std::size_t i) { return scale * value_or_nan(s[key][i]); };
  };
  struct Panel {
    std::string title;
    std::vector<Line> lines;
  };
  const std::vector<Panel> panels = {
      {"finger normal force [N]",
       {{"left", "#1f77b4", col("left_force_n")}, {"right", "#ff7f0e", col("right_force_n")}}},
      {"height [mm]",
       {{"tool", "#2ca02c", elem("tool_xyz_m", 2, 1000.0)},
        {"target object", "#9467bd", elem("focus_xyz_m", 2, 1000.0)}}},
      {"width, slip [mm]",
       {{"gripper width", "#8c564b", scaled("width_m", 1000.0)},
        {"slip in fingers", "#d62728", scaled("slip_m", 1000.0)}}},
  };
  const int h = static_cast<int>(panels.size()) * (kPanelH + kGap) + 20;
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kW << "' height='" << h
    << "' font-family='sans-serif' font-size='10'>\n";
  const auto x_of = [&](double tt) {
    return kLeft + (kW - kLeft - kRight) * (tt - t0) / (t1 - t0);
  };
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int top = static_cast<int>(p) * (kPanelH + kGap) + 12;
    double lo = 1e300, hi = -1e300;
    for (const Line& l : panels[p].lines)
      for (std::size_t i = 0; i < n; ++i) {
        const double y = l.y(i);
        if (std::isfinite(y)) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
      }
    if (lo > hi) lo = 0, hi = 1;
    if (hi - lo < 1e-9) hi = lo + 1;
    const auto y_of = [&](double y) { return top + kPanelH - kPanelH * (y - lo) / (hi - lo); };
    o << "<rect x='" << kLeft << "' y='" << top << "' width='" << kW - kLeft - kRight
      << "' height='" << kPanelH << "' fill='none' stroke='#999'/>\n";
    o << "<text x='" << kLeft + 4 << "' y='" << top - 2 << "'>" << html_escape(panels[p].title)
      << "</text>\n";
    o << "<text x='" << kLeft - 4 << "' y='" << top + 8 << "' text-anchor='end'>" << f2(hi)
      << "</text><text x='" << kLeft - 4 << "' y='" << top + kPanelH << "' text-anchor='end'>"
      << f2(lo) << "</text>\n";
    int legend_x = kW - kRight - 220;
    for (const Line& l : panels[p].lines) {
      std::string d;
      bool pen = false;
      for (std::size_t i = 0; i < n; ++i) {
        const double y = l.y(i);
        if (!std::isfinite(y)) {
          pen = false;
          continue;
        }
        d += (pen ? " L" : " M") + f2(x_of(t[i].get<double>())) + "," + f2(y_of(y));
        pen = true;
      }
      if (!d.empty())
        o << "<path d='" << d << "' fill='none' stroke='" << l.colour << "' stroke-width='1.2'/>\n";
      o << "<text x='" << legend_x << "' y='" << top - 2 << "' fill='" << l.colour << "'>"
        << html_escape(l.label) << "</text>\n";
      legend_x += 110;
    }
  }
  const int bottom = static_cast<int>(panels.size()) * (kPanelH + kGap);
  for (const Json& st : ev.at("stages")) {
    const double x = x_of(st.value("t_s", 0.0));
    o << "<line x1='" << f2(x) << "' y1='10' x2='" << f2(x) << "' y2='" << bottom
      << "' stroke='#666' stroke-dasharray='3,3'/><text x='" << f2(x + 2) << "' y='" << bottom + 8
      << "' fill='#666'>" << html_escape(st.value("stage", "")) << "</text>\n";
  }
  if (decisive_t_s >= 0) {
    const double x = x_of(decisive_t_s);
    o << "<line x1='" << f2(x) << "' y1='10' x2='" << f2(x) << "' y2='" << bottom
      << "' stroke='red' stroke-width='2'/>\n";
  }
  o << "<text x='" << kW - kRight << "' y='" << h - 2 << "' text-anchor='end'>attempt time [s] "
    << f2(t0) << " .. " << f2(t1) << "</text>\n</svg>\n";
  return o.str();
}

void write_analysis_page(const std::filesystem::path& html, const std::filesystem::path& run_dir,
                         const Json& summary, const std::vector<AnalysedAttempt>& failed) {
  const std::filesystem::path files = html.parent_path() / (html.stem().string() + "_files");
  std::filesystem::create_directories(files);
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>Failure analysis: "
    << html_escape(run_dir.filename().string())
    << "</title><style>body{font-family:sans-serif;max-width:1000px;margin:auto}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}"
       ".att{border-top:1px solid #999;margin-top:14px;padding-top:6px}</style></head><body>\n";
  h << "<h1>Why attempts failed: " << html_escape(run_dir.string()) << "</h1>\n";
  h << "<p>" << summary.value("attempts", 0) << " attempts, " << summary.value("failed", 0)
    << " failed; each failed attempt gets the first class whose rule its record and evidence "
       "meet, in the order an attempt unfolds.</p>\n";
  h << "<table><tr><th>class</th><th>count</th><th>share</th><th>rule</th><th>examples</th></tr>\n";
  for (const Json& c : summary.at("classes")) {
    h << "<tr><td>" << html_escape(c.value("label", "")) << "</td><td>" << c.value("count", 0)
      << "</td><td>" << std::lround(100.0 * c.value("share", 0.0)) << "%</td><td>"
      << html_escape(c.value("rule", "")) << "</td><td>";
    for (const Json& e : c.at("examples"))
      h << "<a href='#" << html_escape(e.get<std::string>()) << "'>"
        << html_escape(e.get<std::string>()) << "</a> ";
    h << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const AnalysedAttempt& a : failed) {
    const Json& r = a.record;
    const std::string key = attempt_key(r);
    h << "<div class=att id='" << key << "'><h3>" << key << ": "
      << html_escape(r.value("object", "")) << ", " << html_escape(r.value("controller", ""))
      << "</h3>\n";
    std::string label = a.verdict.cls;
    for (const FailureClass& c : failure_classes())
      if (c.id == a.verdict.cls) label = c.label;
    h << "<p><b>" << html_escape(label) << "</b>: " << html_escape(a.verdict.detail)
      << (a.verdict.t_s >= 0 ? " (at " + f2(a.verdict.t_s) + " s)" : std::string{})
      << "<br>outcome: " << html_escape(r.value("outcome", "")) << "</p>\n";
    if (!a.evidence.is_null()) h << timeline_svg(a.evidence, a.verdict.t_s);
    if (const auto d = read_decision_frame(run_dir, r)) {
      const auto g = decision_grasp_px(r);
      write_depth_with_grasp(files / (key + ".png"), *d, g ? &*g : nullptr,
                             "decision frame: " + r.value("object", ""));
      h << "<br><img src='" << html_escape(files.filename().string() + "/" + key + ".png")
        << "'>\n";
    }
    h << "</div>\n";
  }
  if (failed.empty()) h << "<p>No attempt failed.</p>\n";
  h << "</body></html>\n";
  write_text_atomically(html, h.str());
}

}  // namespace ggtwin::cli
