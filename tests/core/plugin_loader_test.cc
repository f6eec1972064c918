#include "ggtwin/plugin_loader.h"

#include <gtest/gtest.h>

#include <fstream>

#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ggtwin/plugin_registry.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

std::string load_error(const std::filesystem::path& p) {
  try {
    load_plugin_library(p);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, LoadsAGoodPluginAndCreatesAWorkingInstance) {
  const LoadedPlugin p = load_plugin_library(test::test_plugin("good_camera"));
  EXPECT_EQ(p.descriptor().name, "test_constant_camera");
  EXPECT_EQ(p.descriptor().kind, PluginKind::camera);
  EXPECT_EQ(p.descriptor().abi_version, GGTWIN_PLUGIN_ABI_VERSION);
  auto instance = p.create();
  auto& camera = dynamic_cast<DepthCamera&>(*instance);
  PluginContext ctx;
  ctx.params = Params::from_yaml("depth_m: 0.75", "inline");
  camera.configure(ctx);
  const auto frame = camera.grab();
  ASSERT_TRUE(frame.has_value());
  EXPECT_FLOAT_EQ(frame->image.at(3, 3), 0.75f);
}

TEST(PluginLoader, InstanceKeepsLibraryLoadedAfterLoaderIsGone) {
  std::shared_ptr<Plugin> instance;
  {
    const LoadedPlugin p = load_plugin_library(test::test_plugin("good_camera"));
    instance = p.create();
  }
  // The vtable lives in the library: calling through it proves it is still mapped.
  EXPECT_EQ(dynamic_cast<DepthCamera&>(*instance).intrinsics().width, 8);
}

TEST(PluginLoader, RefusesLibraryWithoutEntryPoint) {
  const std::string e = load_error(test::test_plugin("missing_symbol"));
  EXPECT_NE(e.find("not a ggtwin plugin"), std::string::npos) << e;
  EXPECT_NE(e.find("ggtwin_plugin_entry"), std::string::npos) << e;
}

TEST(PluginLoader, RefusesOtherAbiVersionNamingBothVersions) {
  const std::string e = load_error(test::test_plugin("abi_mismatch"));
  // The test plugin declares this ggtwin's version + 998.
  EXPECT_NE(e.find("plugin ABI version " + std::to_string(GGTWIN_PLUGIN_ABI_VERSION + 998u)),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("speaks " + std::to_string(GGTWIN_PLUGIN_ABI_VERSION) + " "), std::string::npos)
      << e;
}

TEST(PluginLoader, RefusesInfoStructOfAnotherSize) {
  const std::string e = load_error(test::test_plugin("size_mismatch"));
  EXPECT_NE(e.find("info struct is"), std::string::npos) << e;
}

TEST(PluginLoader, ReportsMissingLibrary) {
  const std::string e = load_error("/nonexistent/libggtwin_plugin_nothing.so");
  EXPECT_NE(e.find("plugin library not found"), std::string::npos) << e;
}

TEST(PluginLoader, ReportsFileThatIsNotALibrary) {
  const auto dir = test::scratch_dir("not_a_library");
  const auto fake = dir / "libggtwin_plugin_fake.so";
  std::ofstream(fake) << "this is text, not ELF";
  const std::string e = load_error(fake);
  EXPECT_NE(e.find("cannot load plugin library"), std::string::npos) << e;
}

TEST(PluginLoader, FactoryThatThrowsBecomesPluginErrorWithItsMessage) {
  const LoadedPlugin p = load_plugin_library(test::test_plugin("throwing_factory"));
  try {
    (void)p.create();
    FAIL() << "create() should have thrown";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("factory failed: USB device /dev/kinova0 not present"),
              std::string::npos)
        << e.what();
  }
}

TEST(PluginLoader, RefusesInstanceThatDoesNotImplementItsDeclaredKind) {
  const LoadedPlugin p = load_plugin_library(test::test_plugin("wrong_kind"));
  try {
    (void)p.create();
    FAIL() << "create() should have thrown";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("does not implement"), std::string::npos) << e.what();
  }
}

TEST(PluginRegistry, DiscoversGoodPluginsAndListsRefusedOnes) {
  const PluginRegistry r = PluginRegistry::discover({GGTWIN_TEST_PLUGIN_DIR});
  EXPECT_NE(r.find("test_constant_camera"), nullptr);
  EXPECT_NE(r.find("test_throwing_arm"), nullptr);  // loads fine; only create() fails
  EXPECT_EQ(r.find("test_future_abi"), nullptr);
  EXPECT_GE(r.problems().size(), 3u);  // missing symbol, ABI, size
}

}  // namespace
}  // namespace ggtwin
