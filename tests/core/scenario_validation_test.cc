#include <gtest/gtest.h>

#include "ggtwin/error.h"
#include "ggtwin/managed_plugin.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/scenario.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

std::string config_error(const std::string& yaml) {
  try {
    parse_scenario(yaml, "scn.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kValid = R"(name: ok
seed: 3
protocol:
  kind: smoke
camera:
  plugin: test_constant_camera
  depth_m: 0.6
controller: open_loop
)";

TEST(ScenarioFile, ParsesRolesSeedAndProtocol) {
  const Scenario s = parse_scenario(kValid, "scn.yaml");
  EXPECT_EQ(s.name, "ok");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.protocol, "smoke");
  ASSERT_NE(s.role(PluginKind::camera), nullptr);
  EXPECT_EQ(s.role(PluginKind::camera)->plugin, "test_constant_camera");
  EXPECT_EQ(s.role(PluginKind::camera)->mark.str(), "scn.yaml:6:11");
  EXPECT_EQ(s.role(PluginKind::controller)->plugin, "open_loop");  // shorthand form
  EXPECT_EQ(s.role(PluginKind::arm), nullptr);
}

TEST(ScenarioFile, YamlSyntaxErrorNamesFileLineAndColumn) {
  const std::string e = config_error("name: x\nprotocol: {kind: smoke\ncamera: [\n");
  EXPECT_EQ(e.rfind("scn.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

// Found by fuzzing: an alias inside the node it names recursed until the stack ran
// out; nested aliases expand exponentially. Both are refused at a bound, by position.
TEST(ScenarioFile, ARecursiveOrExplodingAliasIsRefused) {
  std::string e = config_error("&a [*a]\n");
  EXPECT_EQ(e.rfind("scn.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b', prev = 'a'; c <= 'i'; prev = c++) {
    bomb += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", " : "") + "*" + prev;
    bomb += "]\n";
  }
  e = config_error(bomb);
  EXPECT_NE(e.find("more than 100000 values"), std::string::npos) << e;
}

TEST(ScenarioFile, UnknownTopLevelKeyIsRefusedWithItsPosition) {
  const std::string e = config_error("protocol: {kind: smoke}\ncamrea:\n  plugin: x\n");
  EXPECT_EQ(e.rfind("scn.yaml:3:3: unknown key 'camrea'", 0), 0u) << e;
}

TEST(ScenarioFile, WrongTypeNamesTheKeyPath) {
  const std::string e = config_error("seed: [1, 2]\nprotocol: {kind: smoke}\n");
  EXPECT_NE(e.find("scn.yaml:1:7: expected an integer, found a list (at seed)"), std::string::npos)
      << e;
}

TEST(ScenarioFile, MissingProtocolIsRefused) {
  EXPECT_NE(config_error("name: x\n").find("missing required key 'protocol'"), std::string::npos);
}

TEST(ScenarioFile, DuplicateKeyIsRefused) {
  EXPECT_NE(
      config_error("protocol: {kind: smoke}\nseed: 1\nseed: 2\n").find("duplicate key 'seed'"),
      std::string::npos);
}

TEST(ScenarioFile, RoleWithoutPluginKeyIsRefused) {
  const std::string e = config_error("protocol: {kind: smoke}\ncamera:\n  folder: x\n");
  EXPECT_NE(e.find("needs a 'plugin' key"), std::string::npos) << e;
}

TEST(ScenarioFile, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), InputError);
}

TEST(ScenarioPlugins, UnknownPluginNamesTheAlternatives) {
  const Scenario s =
      parse_scenario("protocol: {kind: smoke}\ncamera:\n  plugin: sr301\n", "scn.yaml");
  const PluginRegistry r = PluginRegistry::discover({GGTWIN_TEST_PLUGIN_DIR});
  try {
    check_plugins_available(s, r);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("scn.yaml:3:11: no plugin named 'sr301'", 0), 0u) << m;
    EXPECT_NE(m.find("test_constant_camera"), std::string::npos) << m;
  }
}

TEST(ScenarioPlugins, PluginOfAnotherKindIsRefused) {
  const Scenario s =
      parse_scenario("protocol: {kind: smoke}\narm: test_constant_camera\n", "scn.yaml");
  const PluginRegistry r = PluginRegistry::discover({GGTWIN_TEST_PLUGIN_DIR});
  try {
    check_plugins_available(s, r);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is a camera plugin, not a arm"), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioPlugins, UnknownPluginParameterIsRefusedAtConfigure) {
  const Scenario s = parse_scenario(
      "protocol: {kind: smoke}\ncamera:\n  plugin: test_constant_camera\n  depht_m: 2\n",
      "scn.yaml");
  const LoadedPlugin p = load_plugin_library(test::test_plugin("good_camera"));
  ManagedPlugin m(p.create(), PluginKind::camera, "test_constant_camera");
  PluginContext ctx;
  ctx.params = s.role(PluginKind::camera)->params;
  ctx.params.node()->find("plugin")->used = true;
  try {
    m.configure(ctx);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "scn.yaml:4:12: unknown key 'depht_m' (at camera.depht_m)");
  }
}

TEST(Params, TypedReadsConvertAndReportBadValues) {
  const Params p =
      Params::from_yaml("a: 1.5\nb: 7\nc: true\nv: [1, 2, 3]\ns: hello\nbad: abc\n", "p.yaml");
  EXPECT_DOUBLE_EQ(p.get_double("a"), 1.5);
  EXPECT_EQ(p.get_int("b"), 7);
  EXPECT_TRUE(p.get_bool("c", false));
  EXPECT_EQ(p.get_vector("v", 3), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.get_string("s"), "hello");
  EXPECT_DOUBLE_EQ(p.get_double("missing", 4.0), 4.0);
  EXPECT_THROW((void)p.get_double("bad"), ConfigError);
  EXPECT_THROW((void)p.get_vector("v", 2), ConfigError);
  EXPECT_THROW((void)p.get_int("a"), ConfigError);
  EXPECT_THROW((void)p.get_string("missing"), ConfigError);
}

TEST(Params, RelativePathsResolveFromTheScenarioFolder) {
  const Params p = Params::from_yaml("f: data/x.tiff\ng: /abs/y.tiff\n", "p.yaml", "/scenarios");
  EXPECT_EQ(p.get_path("f"), std::filesystem::path("/scenarios/data/x.tiff"));
  EXPECT_EQ(p.get_path("g"), std::filesystem::path("/abs/y.tiff"));
}

TEST(Params, EnvironmentVariablesExpandAndUnsetOnesAreErrors) {
  setenv("GGTWIN_TEST_VAR", "/tmp/zz", 1);
  const Params p =
      Params::from_yaml("f: ${GGTWIN_TEST_VAR}/a\ng: ${GGTWIN_SURELY_UNSET_VAR}/b\n", "p.yaml");
  EXPECT_EQ(p.get_path("f"), std::filesystem::path("/tmp/zz/a"));
  try {
    (void)p.get_path("g");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "p.yaml:2:4: environment variable 'GGTWIN_SURELY_UNSET_VAR' is not set"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ggtwin
