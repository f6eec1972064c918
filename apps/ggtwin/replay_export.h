// The 3-D replays of a report folder: DIR/report/replay/ holds the viewer page with its
// depth-frame drawing, three.js and its orbit controls copied from Debian's libjs-three
// (no network at view time), one
// KEY.js per attempt whose evidence has a replay (the bodies and poses of
// attempt_replay.h with the cycle-by-cycle contacts, stages and target, and the names
// of its meshes), and each distinct mesh once, as meshes/HASH.js (script tags load
// them: file:// pages cannot fetch).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace ggtwin::cli {

class ReplayExport {
 public:
  // three.js from $GGTWIN_THREE_JS_DIR, else /usr/share/javascript/three.
  explicit ReplayExport(const std::filesystem::path& report_dir);
  // False where three.js is not installed: no replay is written then.
  [[nodiscard]] bool available() const { return available_; }
  [[nodiscard]] const std::string& why_not() const { return why_not_; }
  // Writes the attempt's KEY.js and the meshes it needs that are not there yet; its link
  // relative to the run folder, or "" where the evidence has no replay. InputError where
  // the run's mesh store lacks a mesh the evidence names. `frame` is the decision frame's image
  // relative to the replay folder ("" none), `cause` the analysis' class and detail ("" none).
  std::string write(const nlohmann::json& record, const nlohmann::json& evidence,
                    const std::string& caption, const std::string& cause, double cause_t_s,
                    const std::string& frame);

 private:
  std::filesystem::path dir_;
  std::filesystem::path run_dir_;
  bool available_ = false;
  std::string why_not_;
};

}  // namespace ggtwin::cli
