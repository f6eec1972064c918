#include "baseline_runs.h"

#include <fstream>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/evidence_meshes.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

std::string key_of(const std::string& object_set, const std::string& object,
                   const std::string& controller, std::int64_t trial, std::uint64_t seed) {
  return object_set + "/" + object + "/" + controller + "/" + std::to_string(trial) + "/" +
         std::to_string(seed);
}

// Every role but the controller (the protocol's variants say which ones run), as text.
std::string rig_text(const Scenario& s) {
  std::string out;
  for (const auto& [kind, b] : s.roles)
    if (kind != PluginKind::controller)
      out += std::string(to_string(kind)) + "=" + b.plugin + param_tree_text(b.params.node()) + ";";
  return out;
}

std::map<std::string, std::string> variants_text(const GraspProtocolConfig& c) {
  std::map<std::string, std::string> out;
  for (const ControllerVariant& v : c.controllers) out[v.plugin] = param_tree_text(v.params);
  return out;
}

// Why the two configurations would not make the same attempts; "" where they would.
std::string difference(const GraspProtocolConfig& a, const Scenario& sa,
                       const GraspProtocolConfig& b, const Scenario& sb) {
  if (rig_text(sa) != rig_text(sb)) return "its rig is configured otherwise";
  const auto va = variants_text(a), vb = variants_text(b);
  for (const auto& [plugin, text] : va)
    if (vb.count(plugin) && vb.at(plugin) != text)
      return "its controller " + plugin + " is configured otherwise";
  if (a.control_rate_hz != b.control_rate_hz || a.max_attempt_s != b.max_attempt_s ||
      a.lift_hold_s != b.lift_hold_s || a.robot != b.robot ||
      a.pregrasp_check_height_m != b.pregrasp_check_height_m)
    return "its attempt settings differ (control rate, time limit, lift hold, robot)";
  return {};
}

}  // namespace

std::string param_tree_text(const ParamNodePtr& n) {
  if (!n) return "~";
  switch (n->kind) {
    case ParamNode::Kind::null:
      return "~";
    case ParamNode::Kind::scalar:
      return "'" + n->as_string() + "'";
    case ParamNode::Kind::list: {
      std::string out = "[";
      for (const auto& item : n->items) out += param_tree_text(item) + ",";
      return out + "]";
    }
    case ParamNode::Kind::map: {
      std::string out = "{";
      for (const auto& [k, v] : n->entries) out += k + ":" + param_tree_text(v) + ",";
      return out + "}";
    }
  }
  return "?";
}

BaselineRuns::BaselineRuns(const std::vector<std::filesystem::path>& dirs,
                           const GraspProtocolConfig& config, const Scenario& scenario,
                           std::uint64_t seed, std::ostream& out)
    : config_(config) {
  for (const auto& dir : dirs) {
    const auto skip = [&](const std::string& why) {
      out << "baseline " << dir.string() << " not used: " << why << "\n";
    };
    std::ifstream id_in(dir / "run.json");
    const Json id = id_in ? Json::parse(id_in, nullptr, false) : Json();
    if (!id.is_object()) {
      skip("no run.json");
      continue;
    }
    if (id.value("protocol", "") != "static") {
      skip("not a static run");
      continue;
    }
    if (id.value("seed", std::uint64_t{0}) != seed) {
      skip("another seed");
      continue;
    }
    const std::filesystem::path file = id.value("scenario_file", "");
    if (file.empty() || !std::filesystem::exists(file)) {
      skip("its scenario file " + file.string() + " is not there");
      continue;
    }
    std::string why;
    try {
      const Scenario base = load_scenario(file);
      const GraspProtocolConfig base_cfg = read_grasp_protocol_config(
          GraspProtocolKind::static_objects, base.protocol_params, base, RunOptions{});
      why = difference(config, scenario, base_cfg, base);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (!why.empty()) {
      skip(why);
      continue;
    }
    Run run{dir, {}};
    std::ifstream in(dir / "trials.jsonl");
    for (std::string line; std::getline(in, line);) {
      const Json r = Json::parse(line, nullptr, false);
      if (!r.is_object() || !r.contains("seed")) continue;  // a torn tail
      run.by_key[key_of(r.value("object_set", ""), r.value("object", ""), r.value("controller", ""),
                        r.value("attempt", std::int64_t{-1}), r["seed"].get<std::uint64_t>())] = r;
    }
    runs_.push_back(std::move(run));
  }
}

Json BaselineRuns::adopt(const GraspJob& job, const std::string& scenario_name,
                         const std::filesystem::path& out_dir, bool keep_evidence) const {
  if (job.sigma != 0.0 || config_.clutter() || config_.moves || job.objects.size() != 1)
    return nullptr;
  const std::string key =
      key_of(config_.object_set_of[job.objects.front()], job.object_label,
             config_.controllers[job.controller].plugin, job.trial, job.attempt_seed);
  for (const Run& run : runs_) {
    const auto it = run.by_key.find(key);
    if (it == run.by_key.end()) continue;
    Json r = it->second;
    const std::int64_t from_job = r.value("job", std::int64_t{-1});
    r["job"] = job.index;
    r["job_lines"] = 1;
    r["protocol"] = protocol_name(config_.kind);
    r["scenario"] = scenario_name;
    // Where it came from goes with the timing: outside it the record is what running the
    // job would give (a sharded run takes fewer jobs from its baseline, and must merge equal).
    r["timing"]["taken_from"] = {{"run", run.dir.string()}, {"job", from_job}};
    const std::string stem = "job" + std::to_string(job.index) + "_0";
    for (const auto& [field, sub, ext] : {std::tuple{"frame_file", "frames", ".npy"},
                                          {"decision_frames_file", "frames", ".json"},
                                          {"evidence_file", "evidence", ".json"}}) {
      if (!r.contains(field)) continue;
      if (out_dir.empty() || (std::string(field) == "evidence_file" && !keep_evidence)) {
        r.erase(field);
        continue;
      }
      const std::string name = std::string(sub) + "/" + stem + ext;
      const std::filesystem::path from = run.dir / r[field].get<std::string>();
      if (std::string(field) == "evidence_file")
        copy_evidence_file(from, out_dir / name);  // with the meshes it names
      else
        copy_file_atomically(from, out_dir / name);
      r[field] = name;
    }
    return r;
  }
  return nullptr;
}

}  // namespace ggtwin::sim
