#include "replay_export.h"

#include <cstdlib>
#include <map>
#include <set>

#include "depth_frames_js.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/evidence_meshes.h"
#include "replay_viewer_html.h"
#include "trial_records.h"

namespace ggtwin::cli {

using Json = nlohmann::json;

ReplayExport::ReplayExport(const std::filesystem::path& report_dir)
    : dir_(report_dir / "replay"), run_dir_(report_dir.parent_path()) {
  const char* env = std::getenv("GGTWIN_THREE_JS_DIR");
  const std::filesystem::path three =
      env != nullptr && *env != '\0' ? env : "/usr/share/javascript/three";
  const std::filesystem::path lib = three / "three.min.js";
  const std::filesystem::path controls =
      three / "examples" / "js" / "controls" / "OrbitControls.js";
  if (!std::filesystem::exists(lib) || !std::filesystem::exists(controls)) {
    why_not_ = "no three.js at " + three.string() +
               " (install Debian's libjs-three, or set GGTWIN_THREE_JS_DIR)";
    return;
  }
  std::filesystem::create_directories(dir_ / "meshes");
  copy_file_atomically(lib, dir_ / "three.min.js");
  copy_file_atomically(controls, dir_ / "OrbitControls.js");
  write_text_atomically(dir_ / "viewer.html", kReplayViewerHtml);
  write_text_atomically(dir_ / "depth_frames.js", kDepthFramesJs);
  available_ = true;
}

std::string ReplayExport::write(const Json& record, const Json& evidence,
                                const std::string& caption, const std::string& cause,
                                double cause_t_s, const std::string& frame) {
  if (!available_ || !evidence.is_object() || !evidence.contains("replay")) return {};
  const Json& replay = evidence["replay"];
  const Json& series = evidence["series"];
  // Each mesh once per report, named by its content, as the run stores it.
  const Json meshes =
      sim::read_replay_meshes(run_dir_ / record.value("evidence_file", ""), evidence);
  std::map<std::string, std::string> name_of;  // the evidence's id -> the report's file
  for (const auto& [id, mesh] : meshes.items()) {
    const std::string text = mesh.dump();
    const std::string name = sim::mesh_content_hash(text);
    name_of[id] = name;
    const std::filesystem::path file = dir_ / "meshes" / (name + ".js");
    if (std::filesystem::exists(file)) continue;
    write_text_atomically(file, "(window.GGTWIN_MESHES = window.GGTWIN_MESHES || {})[\"" + name +
                                    "\"] = " + text + ";\n");
  }
  Json bodies = replay["bodies"];
  for (Json& b : bodies) {
    const auto it = name_of.find(b.value("mesh", ""));
    if (it == name_of.end())
      throw InputError((run_dir_ / record.value("evidence_file", "")).string() + ": body " +
                       b.value("name", "?") + " has no mesh");
    b["mesh"] = it->second;
  }
  std::set<std::string> mesh_names;  // two ids of old inline evidence may hold one mesh
  for (const auto& [id, name] : name_of) mesh_names.insert(name);
  Json data = {{"caption", caption},
               {"object", record.value("object", "")},
               {"outcome", record.value("outcome", "")},
               {"cause", cause},
               {"cause_t_s", cause_t_s >= 0 ? Json(cause_t_s) : Json(nullptr)},
               {"frame", frame},
               {"stages", evidence.value("stages", Json::array())},
               {"bodies", std::move(bodies)},
               {"meshes", std::move(mesh_names)},
               {"poses", replay["poses"]},
               {"camera", replay["camera"]},
               {"frames", replay.value("frames", Json::array())}};
  // Only the series the viewer draws.
  for (const char* k : {"t_s", "width_m", "left_force_n", "right_force_n", "left_contact_xyz_m",
                        "right_contact_xyz_m", "target"})
    data["series"][k] = series.value(k, Json::array());
  if (series.contains("focus_xyz_m") && !series["focus_xyz_m"].empty())
    data["focus_start"] = series["focus_xyz_m"][0];
  const std::string key = attempt_key(record);
  write_text_atomically(dir_ / (key + ".js"), "window.GGTWIN_REPLAY = " + data.dump() + ";\n");
  return "report/replay/viewer.html?a=" + key;
}

}  // namespace ggtwin::cli
