#include "shard_merge.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/evidence_meshes.h"
#include "ggtwin/sim/grasp_summary.h"

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

Json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": not there");
  Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(file.string() + ": not JSON");
  return j;
}

std::string shard_name(const Json& id) {
  return std::to_string(id["shard"].value("index", 0)) + "/" +
         std::to_string(id["shard"].value("count", 0));
}

// A shard's complete jobs: job -> its lines (a torn tail, or a job short of its
// job_lines, is left out: the shard is then incomplete).
std::map<std::int64_t, std::vector<Json>> complete_jobs(const std::filesystem::path& file) {
  std::map<std::int64_t, std::vector<Json>> jobs;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    Json r = Json::parse(line, nullptr, false);
    if (!r.is_object() || !r.contains("job")) continue;
    jobs[r["job"].get<std::int64_t>()].push_back(std::move(r));
  }
  for (auto it = jobs.begin(); it != jobs.end();)
    if (static_cast<std::int64_t>(it->second.size()) !=
        it->second.front().value("job_lines", std::int64_t{1}))
      it = jobs.erase(it);
    else
      ++it;
  return jobs;
}

void refuse_existing(const std::filesystem::path& out) {
  if (std::filesystem::exists(out) && !std::filesystem::is_empty(out))
    throw InputError(out.string() + " is not empty: merge writes a new run folder");
}

}  // namespace

ShardProgress shard_progress(const std::filesystem::path& dir) {
  ShardProgress p;
  if (std::ifstream suite_in(dir / "suite.json"); suite_in) {
    const Json suite = Json::parse(suite_in, nullptr, false);
    if (!suite.is_object() || !suite.contains("members")) return p;
    for (const Json& m : suite["members"]) {
      const ShardProgress member = shard_progress(dir / m.value("folder", m.value("name", "")));
      p.done += member.done;
      p.expected += member.expected;
      p.started = p.started || member.started;
      p.all_started = p.all_started && member.started;
    }
    return p;
  }
  std::ifstream in(dir / "run.json");
  if (!in) return p;
  const Json id = Json::parse(in, nullptr, false);
  if (!id.is_object() || !id.contains("shard")) return p;
  p.started = true;
  const int index = id["shard"].value("index", 0), n = std::max(1, id["shard"].value("count", 1));
  const auto jobs_total = id.value("jobs", std::int64_t{0});
  for (std::int64_t j = 0; j < jobs_total; ++j) p.expected += j % n == index - 1;
  for (const auto& [j, lines] : complete_jobs(dir / "trials.jsonl")) p.done += j % n == index - 1;
  return p;
}

MergeResult merge_shards(const std::filesystem::path& out,
                         const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError("merge: no shard folders given");
  refuse_existing(out);
  Json identity;  // run.json without shard and scenario_file: the same in every shard
  std::string scenario_file;
  int count = 0;
  std::map<int, std::filesystem::path> by_index;
  std::vector<Json> records;
  struct Copy {
    std::filesystem::path from, to;
    bool evidence = false;  // with the meshes it names
  };
  std::vector<Copy> copies;  // after the checks
  double wall_s = 0.0;
  int threads = 0;
  for (const auto& dir : dirs) {
    Json id = read_json_file(dir / "run.json");
    if (!id.contains("shard") || !id["shard"].is_object())
      throw InputError(dir.string() +
                       " is not a shard (its run.json has no shard; run with --shard I/N)");
    const int index = id["shard"].value("index", 0), n = id["shard"].value("count", 0);
    Json common = id;
    common.erase("shard");
    common.erase("scenario_file");
    if (identity.is_null()) {
      identity = common;
      count = n;
    } else if (common != identity || n != count) {
      throw InputError(dir.string() + " (shard " + shard_name(id) +
                       ") is a shard of another run than " + dirs.front().string());
    }
    if (!by_index.emplace(index, dir).second)
      throw InputError("shard " + shard_name(id) + " is given twice (" + by_index[index].string() +
                       ", " + dir.string() + ")");
    const auto jobs_total = id.value("jobs", std::int64_t{0});
    std::int64_t expected = 0;
    for (std::int64_t j = 0; j < jobs_total; ++j) expected += j % n == index - 1;
    const auto jobs = complete_jobs(dir / "trials.jsonl");
    std::int64_t done = 0;
    for (const auto& [j, lines] : jobs) {
      if (j % n != index - 1 || j >= jobs_total)
        throw InputError(dir.string() + " (shard " + shard_name(id) + ") holds job " +
                         std::to_string(j) + ", which is not its own");
      ++done;
      for (const Json& r : lines) {
        for (const char* field : {"frame_file", "decision_frames_file", "evidence_file"})
          if (r.contains(field) && r[field].is_string())
            copies.push_back({dir / r[field].get<std::string>(), out / r[field].get<std::string>(),
                              std::string(field) == "evidence_file"});
        records.push_back(r);
      }
    }
    if (done != expected)
      throw InputError("shard " + shard_name(id) + " (" + dir.string() + ") is incomplete: " +
                       std::to_string(done) + " of " + std::to_string(expected) +
                       " jobs; resume it with the same ggtwin run ... --shard " + shard_name(id) +
                       " --out " + dir.string());
    if (std::ifstream s(dir / "summary.json"); s) {
      const Json summary = Json::parse(s, nullptr, false);
      if (summary.is_object()) {
        wall_s += summary.value("wall_time_s", 0.0);
        threads += summary.value("threads", 0);
      }
    }
    if (dir == dirs.front()) scenario_file = id.value("scenario_file", "");
  }
  for (int i = 1; i <= count; ++i)
    if (!by_index.count(i))
      throw InputError("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing");
  std::sort(records.begin(), records.end(), [](const Json& a, const Json& b) {
    return std::make_pair(a["job"].get<std::int64_t>(), a.value("attempt_in_run", 0)) <
           std::make_pair(b["job"].get<std::int64_t>(), b.value("attempt_in_run", 0));
  });
  std::filesystem::create_directories(out);
  for (const Copy& c : copies) {
    if (c.evidence)
      sim::copy_evidence_file(c.from, c.to);
    else
      copy_file_atomically(c.from, c.to);
  }
  std::string text;
  MergeResult result;
  result.shards = by_index.size();
  result.jobs = static_cast<std::size_t>(identity.value("jobs", std::int64_t{0}));
  for (const Json& r : records) {
    text += r.dump() + "\n";
    ++result.attempts;
    result.successes += r.value("success", false) ? 1 : 0;
  }
  write_text_atomically(out / "trials.jsonl", text);
  sim::SummaryInputs in;
  in.scenario = identity.value("scenario", "");
  in.protocol = identity.value("protocol", "");
  in.seed = identity.value("seed", std::uint64_t{0});
  in.wall_time_s = wall_s;
  in.threads = std::max(1, threads);
  write_text_atomically(out / "summary.json", sim::summarize_trials(records, in).dump(2) + "\n");
  // run.json last: a folder with it is a complete run (as one ggtwin run leaves it).
  identity["scenario_file"] = scenario_file;
  write_text_atomically(out / "run.json", identity.dump(2) + "\n");
  return result;
}

void merge_suite_shards(const std::filesystem::path& out,
                        const std::vector<std::filesystem::path>& dirs, std::ostream& log) {
  refuse_existing(out);
  const Json suite = read_json_file(dirs.front() / "suite.json");
  for (const auto& dir : dirs)
    if (read_json_file(dir / "suite.json").value("suite", "") != suite.value("suite", ""))
      throw InputError(dir.string() + " holds another suite than " + dirs.front().string());
  for (const Json& m : suite["members"]) {
    const std::string folder = m.value("folder", m.value("name", ""));
    std::vector<std::filesystem::path> member_dirs;
    for (const auto& dir : dirs) member_dirs.push_back(dir / folder);
    const MergeResult r = merge_shards(out / folder, member_dirs);
    log << folder << ": " << r.shards << " shards, " << r.attempts << " attempts, " << r.successes
        << " held\n";
  }
  write_text_atomically(out / "suite.json", suite.dump(2) + "\n");
}

}  // namespace ggtwin::cli
