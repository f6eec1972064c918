// The 3-D replay's meshes are stored once per run folder (evidence/meshes/HASH.json),
// the evidence naming them by content hash: the same files whatever the thread count,
// shared by the attempts that see the same table and arm, carried by `ggtwin merge`,
// written once more per report (report/replay/meshes/HASH.js); a missing one is a
// one-line error.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "ggtwin/sim/evidence_meshes.h"
#include "protocol_test_support.h"

namespace ggtwin::test {
namespace {

using Json = nlohmann::json;

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file under `dir` by its path relative to it, with its text.
std::map<std::string, std::string> files_under(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      out[std::filesystem::relative(e.path(), dir).generic_string()] = text_of(e.path());
  return out;
}

Json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

TEST(ReplayMeshes, AreStoredOncePerRunWhateverTheThreadsAndOnceMorePerReport) {
  const auto scenario =
      write_scenario("replay_meshes", blocks_scenario("static", "[open_loop]", 1));
  const auto dir = scenario.parent_path();
  for (const char* threads : {"1", "2"}) {
    const auto r = run_ggtwin("run " + scenario.string() + " --out " +
                              (dir / (std::string("t") + threads)).string() + " --threads " +
                              threads + " --record all");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto run = dir / "t2";
  // Byte for byte the same evidence and meshes on one thread as on two.
  const auto evidence = files_under(run / "evidence");
  EXPECT_EQ(files_under(dir / "t1" / "evidence"), evidence);

  std::set<std::string> named;  // every mesh some evidence names
  std::vector<std::set<std::string>> per_attempt;
  for (const Json& t : read_trials(run)) {
    const auto file = run / t["evidence_file"].get<std::string>();
    const Json ev = read_json(file);
    const Json& replay = ev["replay"];
    std::set<std::string> mine;
    for (const Json& b : replay["bodies"]) {
      const std::string h = b["mesh"].get<std::string>();
      EXPECT_EQ(replay["meshes"][h], "meshes/" + h + ".json") << b.dump();
      mine.insert(h);
    }
    // The files' text is what the hash names, and they read back as meshes.
    const Json meshes = sim::read_replay_meshes(file, ev);
    EXPECT_EQ(meshes.size(), replay["meshes"].size());
    for (const auto& [h, m] : meshes.items()) {
      EXPECT_EQ(sim::mesh_content_hash(text_of(file.parent_path() / ("meshes/" + h + ".json"))), h);
      EXPECT_FALSE(m["v"].empty());
    }
    // No vertices in the evidence itself.
    EXPECT_EQ(text_of(file).find("\"v\":["), std::string::npos) << file;
    named.insert(mine.begin(), mine.end());
    per_attempt.push_back(std::move(mine));
  }
  ASSERT_EQ(per_attempt.size(), 2u);
  std::set<std::string> stored;
  for (const auto& [path, text] : evidence)
    if (path.rfind("meshes/", 0) == 0) stored.insert(path.substr(7, path.size() - 12));
  EXPECT_EQ(stored, named);
  // The table and the arm are the same in both attempts: stored once for both.
  std::size_t shared = 0;
  for (const std::string& h : per_attempt[0]) shared += per_attempt[1].count(h);
  EXPECT_GE(shared, per_attempt[0].size() - 1) << "only the block should differ";
  EXPECT_LT(stored.size(), per_attempt[0].size() + per_attempt[1].size());

  // Two shards merged: their meshes come along, each once.
  std::string shards;
  for (int i = 1; i <= 2; ++i) {
    const auto out = dir / ("shard" + std::to_string(i));
    const auto r = run_ggtwin("run " + scenario.string() + " --shard " + std::to_string(i) +
                              "/2 --threads 1 --record all --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    shards += " " + out.string();
  }
  const auto m = run_ggtwin("merge " + (dir / "merged").string() + shards);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(files_under(dir / "merged" / "evidence"), evidence);

  // The report writes each mesh once more, as a script the viewer loads.
  const auto report = run_ggtwin("report " + run.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  std::set<std::string> scripts;
  for (const auto& [path, text] : files_under(run / "report" / "replay" / "meshes")) {
    scripts.insert(path);
    EXPECT_EQ(text.rfind("(window.GGTWIN_MESHES", 0), 0u) << path;
  }
  EXPECT_EQ(scripts.size(), stored.size());
  for (const char* key : {"job0_0", "job1_0"}) {
    const std::string js = text_of(run / "report" / "replay" / (std::string(key) + ".js"));
    EXPECT_EQ(js.find("\"v\":["), std::string::npos) << key;
  }

  // A run folder that lost a mesh: one line naming it, exit 2.
  std::filesystem::remove(run / "evidence" / "meshes" / (*stored.begin() + ".json"));
  const auto broken = run_ggtwin("report " + run.string());
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_NE(broken.output.find(*stored.begin() + ".json: missing"), std::string::npos)
      << broken.output;
}

}  // namespace
}  // namespace ggtwin::test
