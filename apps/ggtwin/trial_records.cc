#include "trial_records.h"

#include <fstream>
#include <iterator>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/npy.h"

namespace ggtwin::cli {

std::vector<nlohmann::json> read_trial_records(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string() +
                     ": no trial records (run `ggtwin run SCENARIO --out DIR` first)");
  std::vector<nlohmann::json> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      if (in.peek() == EOF) break;  // a torn last line of a killed run
      throw InputError(file.string() + ":" + std::to_string(n) + ": not JSON");
    }
    out.push_back(std::move(j));
  }
  if (out.empty()) throw InputError(file.string() + ": no trial records");
  return out;
}

std::optional<DepthImage> read_decision_frame(const std::filesystem::path& run_dir,
                                              const nlohmann::json& record) {
  if (!record.contains("frame_file") || !record["frame_file"].is_string()) return std::nullopt;
  const auto file = run_dir / record["frame_file"].get<std::string>();
  if (!std::filesystem::exists(file)) return std::nullopt;
  const NpyArray a = read_npy(file);
  if (a.shape.size() != 2) return std::nullopt;
  DepthImage d;
  d.height = static_cast<int>(a.shape[0]);
  d.width = static_cast<int>(a.shape[1]);
  d.depth_m = a.data;
  return d;
}

std::optional<ImageGrasp> decision_grasp_px(const nlohmann::json& t) {
  if (!t.contains("grasp") || !t["grasp"].is_object() || !t["grasp"].contains("pixel"))
    return std::nullopt;
  const nlohmann::json& px = t["grasp"]["pixel"];
  return ImageGrasp{px["u_px"].get<double>(), px["v_px"].get<double>(),
                    px["angle_rad"].get<double>(), px["width_px"].get<double>(),
                    t["grasp"].value("quality", 0.0)};
}

std::string attempt_key(const nlohmann::json& t) {
  return "job" + std::to_string(t.value("job", 0)) + "_" +
         std::to_string(t.value("attempt_in_run", 0));
}

nlohmann::json read_evidence(const std::filesystem::path& dir, const nlohmann::json& r) {
  if (!r.contains("evidence_file") || !r["evidence_file"].is_string()) return nullptr;
  std::ifstream in(dir / r["evidence_file"].get<std::string>());
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  const auto array_at = [&j](const char* k) { return j.contains(k) && j[k].is_array(); };
  if (j.is_discarded() || !j.is_object() || !j.contains("series") || !j["series"].is_object() ||
      !j["series"].contains("t_s") || !j["series"]["t_s"].is_array() || !array_at("stages") ||
      !array_at("objects"))
    throw InputError((dir / r["evidence_file"].get<std::string>()).string() +
                     ": not an evidence file");
  return j;
}

nlohmann::json read_attempt_frames(const std::filesystem::path& dir, const nlohmann::json& r) {
  if (r.contains("decision_frames_file") && r["decision_frames_file"].is_string()) {
    const std::filesystem::path file = dir / r["decision_frames_file"].get<std::string>();
    std::ifstream in(file);
    if (!in) return nullptr;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("frames") || !j["frames"].is_array())
      throw InputError(file.string() + ": not a decision-frames file");
    return j["frames"];
  }
  const nlohmann::json ev = read_evidence(dir, r);
  if (ev.is_null() || !ev.contains("replay") || !ev["replay"].contains("frames")) return nullptr;
  return ev["replay"]["frames"];
}

}  // namespace ggtwin::cli
