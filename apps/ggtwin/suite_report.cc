#include "suite_report.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/scenario_suite.h"
#include "html_text.h"

namespace ggtwin::cli {

int write_suite_report(const std::filesystem::path& dir,
                       const std::function<int(const std::filesystem::path&)>& member_report) {
  std::ifstream in(dir / "suite.json");
  const nlohmann::json suite = nlohmann::json::parse(in, nullptr, false);
  if (suite.is_discarded() || !suite.contains("members"))
    throw InputError((dir / "suite.json").string() + ": not a suite record");
  std::ostringstream members_html;
  std::string fig8;
  for (const auto& m : suite["members"]) {
    const std::string folder = m.value("folder", m.value("name", ""));
    const std::string name = html_escape(m.value("name", folder));
    if (!std::filesystem::exists(dir / folder / "trials.jsonl")) {
      members_html << "<li>" << name << ": not run yet</li>\n";
      continue;
    }
    member_report(dir / folder);
    members_html << "<li><a href='" << html_escape(folder) << "/report.html'>" << name
                 << "</a></li>\n";
    std::ifstream sf(dir / folder / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(sf, nullptr, false);
    if (!s.is_discarded() && s.value("protocol", "") == "kinematic_error")
      fig8 = folder + "/report/success_vs_sigma.svg";
  }

  std::ostringstream h;
  const std::string title = html_escape(suite.value("suite", "suite"));
  h << "<!doctype html><html><head><meta charset='utf-8'><title>ggtwin: " << title
    << "</title><style>body{font-family:sans-serif;margin:2em;max-width:1200px}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;"
       "text-align:left}td.no{color:#b00}</style></head><body>\n<h1>"
    << title << "</h1>\n<p>" << html_escape(suite.value("description", ""))
    << ". Success counts with 95 % Wilson intervals; the paper's interval comes from its "
       "count (a percentage: of as many attempts as the twin's row, 10 per object as in the "
       "paper), and <i>twin inside</i> says whether the twin's rate lies in it.</p>\n";
  h << "<table><tr><th>experiment</th><th>row</th><th>twin</th><th>%</th><th>95 %</th>"
       "<th>paper</th><th>paper's 95 %</th><th>twin inside</th></tr>\n";
  for (const SuiteRow& r : suite_rows(dir)) {
    char cells[160];
    const double rate = r.trials > 0 ? 100.0 * r.successes / r.trials : 0.0;
    std::snprintf(cells, sizeof cells, "<td>%lld/%lld</td><td>%.1f</td><td>%.1f&ndash;%.1f</td>",
                  static_cast<long long>(r.successes), static_cast<long long>(r.trials), rate,
                  100 * r.ci95_low, 100 * r.ci95_high);
    std::string inside = "<td></td><td></td>";
    if (r.twin_inside_paper) {
      char paper_ci[64];
      std::snprintf(paper_ci, sizeof paper_ci, "<td>%.1f&ndash;%.1f</td>", 100 * r.paper_ci95_low,
                    100 * r.paper_ci95_high);
      inside =
          std::string(paper_ci) + (*r.twin_inside_paper ? "<td>yes</td>" : "<td class=no>no</td>");
    }
    h << "<tr><td><a href='" << html_escape(r.experiment) << "/report.html'>"
      << html_escape(r.experiment) << "</a></td><td>" << html_escape(r.row) << "</td>" << cells
      << "<td>" << html_escape(r.paper) << "</td>" << inside << "</tr>\n";
  }
  h << "</table>\n";
  if (!fig8.empty())
    h << "<h2>Success against kinematic error (Fig. 8)</h2>\n<img src='" << html_escape(fig8)
      << "' alt='success vs sigma'>\n";
  h << "<h2>Each experiment</h2>\n<ul>\n" << members_html.str() << "</ul>\n</body></html>\n";
  write_text_atomically(dir / "report.html", h.str());
  std::cout << "wrote " << (dir / "report.html").string() << "\n";
  return 0;
}

}  // namespace ggtwin::cli
