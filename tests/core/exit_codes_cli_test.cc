#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.h"

namespace ggtwin {
namespace {

TEST(CliExitCodes, VersionAndHelpSucceed) {
  EXPECT_EQ(test::run_ggtwin("--version").exit_code, 0);
  EXPECT_EQ(test::run_ggtwin("run --help").exit_code, 0);
  EXPECT_EQ(test::run_ggtwin("plugins --help").exit_code, 0);
}

TEST(CliExitCodes, UnknownSubcommandOrFlagIsBadInput) {
  EXPECT_EQ(test::run_ggtwin("frobnicate").exit_code, 2);
  EXPECT_EQ(test::run_ggtwin("plugins --no-such-flag").exit_code, 2);
  EXPECT_EQ(test::run_ggtwin("--log-level loud plugins").exit_code, 2);
}

TEST(CliRun, BrokenYamlExitsTwoWithOneLineNamingTheFile) {
  const auto dir = test::scratch_dir("cli_broken_yaml");
  const auto file = dir / "broken.yaml";
  std::ofstream(file) << "name: broken\nprotocol: {kind: smoke\ncamera: [\n";
  const auto r = test::run_ggtwin("run " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output.rfind("ggtwin: error: " + file.string() + ":", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(CliRun, MissingScenarioFileExitsTwo) {
  const auto r = test::run_ggtwin("run /nonexistent/x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/x.yaml: scenario file not found"), std::string::npos)
      << r.output;
}

TEST(CliRun, UnknownPluginExitsTwoNamingLineAndColumn) {
  const auto dir = test::scratch_dir("cli_unknown_plugin");
  const auto file = dir / "s.yaml";
  std::ofstream(file) << "protocol: {kind: smoke}\ncamera:\n  plugin: no_such_camera\n";
  const auto r = test::run_ggtwin("run " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file.string() + ":3:11: no plugin named 'no_such_camera'"),
            std::string::npos)
      << r.output;
}

TEST(CliPlugins, JsonListsEveryRoleWithNameKindAbiPath) {
  const auto r = test::run_ggtwin("plugins --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_TRUE(j.is_array());
  std::set<std::string> kinds;
  for (const auto& p : j) {
    for (const char* key : {"name", "kind", "abi", "path"})
      EXPECT_TRUE(p.contains(key)) << p.dump();
    EXPECT_TRUE(std::filesystem::exists(p["path"].get<std::string>()));
    kinds.insert(p["kind"].get<std::string>());
  }
  for (const char* k : {"camera", "arm", "gripper", "detector", "controller", "world"}) {
    EXPECT_TRUE(kinds.count(k)) << "no " << k << " plugin listed";
  }
}

}  // namespace
}  // namespace ggtwin
