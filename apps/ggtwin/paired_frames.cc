#include "paired_frames.h"

#include <map>
#include <sstream>

#include "depth_frames_js.h"
#include "ggtwin/atomic_file.h"
#include "html_text.h"
#include "pair_view_html.h"
#include "trial_records.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

// One side of a pair: its run, outcome, frames, and its 3-D replay where the run's
// report has one (relative to the pairs folder).
Json side_json(const RunRecords& run, const Json& record, const std::filesystem::path& pairs_dir) {
  const std::filesystem::path dir(run.label);
  Json frames = read_attempt_frames(dir, record);
  Json side = {{"label", run.label + " " + attempt_key(record)},
               {"outcome", record.value("outcome", "") +
                               (record.value("success", false) ? " (success)" : " (failure)")},
               {"frames", frames.is_array() ? frames : Json::array()},
               {"note", record.value("rig", "") == "real"
                            ? "No frames kept for this attempt."
                            : "No frames kept: the twin keeps them with an attempt's evidence "
                              "(failed attempts by default; ggtwin run --record all keeps "
                              "every one)."},
               {"replay", ""}};
  const std::string key = attempt_key(record);
  const std::filesystem::path replay = dir / "report" / "replay";
  if (std::filesystem::exists(replay / (key + ".js")))
    side["replay"] = (std::filesystem::relative(std::filesystem::absolute(replay),
                                                std::filesystem::absolute(pairs_dir)) /
                      ("viewer.html?a=" + key))
                         .generic_string();
  return side;
}

std::string pair_title(const Json& r) {
  char sigma[32];
  std::snprintf(sigma, sizeof sigma, "%g", r.value("sigma", 0.0));
  return r.value("object", "") + " (" + r.value("object_set", "") + "), " +
         r.value("controller", "") + ", sigma " + sigma + ", attempt " +
         std::to_string(r.value("attempt", -1)) + " (" + r.value("protocol", "") + ")";
}

}  // namespace

std::string write_paired_frames(const RunRecords& a, const RunRecords& b,
                                const std::filesystem::path& html_file) {
  const std::string folder = html_file.stem().string() + "_pairs";
  const std::filesystem::path pairs_dir = html_file.parent_path() / folder;
  std::map<std::string, const Json*> b_by_key;
  for (const Json& t : b.trials) b_by_key.emplace(attempt_pair_key(t), &t);
  struct Pair {
    const Json* a;
    const Json* b;
    Json data;
  };
  std::vector<Pair> pairs;
  for (const Json& ta : a.trials) {
    const auto it = b_by_key.find(attempt_pair_key(ta));
    if (it == b_by_key.end()) continue;
    Json data = {{"title", pair_title(ta)},
                 {"a", side_json(a, ta, pairs_dir)},
                 {"b", side_json(b, *it->second, pairs_dir)}};
    pairs.push_back({&ta, it->second, std::move(data)});
  }
  std::ostringstream h;
  h << "<h2>Depth frames of paired attempts</h2>";
  int with_frames = 0;
  for (const Pair& p : pairs)
    if (!p.data["a"]["frames"].empty() || !p.data["b"]["frames"].empty()) ++with_frames;
  if (with_frames == 0) {
    h << "<p>No paired attempt kept its depth frames (a real run keeps every attempt's; "
         "the twin keeps them with an attempt's evidence: failed attempts by default, "
         "every one with <code>ggtwin run --record all</code>).</p>";
    return h.str();
  }
  std::filesystem::create_directories(pairs_dir);
  write_text_atomically(pairs_dir / "pair_view.html", kPairViewHtml);
  write_text_atomically(pairs_dir / "depth_frames.js", kDepthFramesJs);
  h << "<p>Each paired attempt's depth frames, both runs side by side with the detector's "
       "best grasp in each (a slider over the attempt's time):</p><table><tr><th>pair</th>"
       "<th>A</th><th>B</th><th>A frames</th><th>B frames</th><th></th></tr>";
  int n = 0;
  for (Pair& p : pairs) {
    const bool has = !p.data["a"]["frames"].empty() || !p.data["b"]["frames"].empty();
    h << "<tr><td>" << html_escape(p.data["title"].get<std::string>()) << "</td><td>"
      << html_escape(p.a->value("outcome", "")) << "</td><td>"
      << html_escape(p.b->value("outcome", "")) << "</td><td>" << p.data["a"]["frames"].size()
      << "</td><td>" << p.data["b"]["frames"].size() << "</td><td>";
    if (has) {
      p.data["count"] = with_frames;
      p.data["back"] = "../" + html_file.filename().string();
      write_text_atomically(pairs_dir / ("pair" + std::to_string(n) + ".js"),
                            "window.GGTWIN_PAIR = " + p.data.dump() + ";\n");
      h << "<a href=\"" << html_escape(folder) << "/pair_view.html?p=" << n << "\">frames</a>";
      ++n;
    }
    h << "</td></tr>";
  }
  h << "</table>";
  return h.str();
}

}  // namespace ggtwin::cli
