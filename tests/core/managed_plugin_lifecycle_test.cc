#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "ggtwin/managed_plugin.h"
#include "ggtwin/plugin_loader.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

PluginContext probe_context(const std::filesystem::path& log) {
  PluginContext ctx;
  ctx.params = Params::from_yaml("log_file: " + log.string(), "inline");
  return ctx;
}

TEST(ManagedPlugin, RunsTheFullLifecycleInOrder) {
  const auto log = test::scratch_dir("lifecycle_full") / "calls.txt";
  const LoadedPlugin p = load_plugin_library(test::test_plugin("lifecycle_probe"));
  ManagedPlugin m(p.create(), PluginKind::controller, "probe");
  m.configure(probe_context(log));
  m.activate();
  m.deactivate();
  m.cleanup();
  EXPECT_EQ(read_all(log), "configure\nactivate\ndeactivate\ncleanup\n");
}

TEST(ManagedPlugin, DestructorUnwindsAnActivePlugin) {
  const auto log = test::scratch_dir("lifecycle_unwind") / "calls.txt";
  {
    const LoadedPlugin p = load_plugin_library(test::test_plugin("lifecycle_probe"));
    ManagedPlugin m(p.create(), PluginKind::controller, "probe");
    m.configure(probe_context(log));
    m.activate();
  }
  EXPECT_EQ(read_all(log), "configure\nactivate\ndeactivate\ncleanup\n");
}

TEST(ManagedPlugin, RefusesTransitionsOutOfOrder) {
  const auto log = test::scratch_dir("lifecycle_order") / "calls.txt";
  const LoadedPlugin p = load_plugin_library(test::test_plugin("lifecycle_probe"));
  ManagedPlugin m(p.create(), PluginKind::controller, "probe");
  EXPECT_THROW(m.activate(), std::logic_error);
  m.configure(probe_context(log));
  EXPECT_THROW(m.configure(probe_context(log)), std::logic_error);
  EXPECT_THROW(m.deactivate(), std::logic_error);
}

}  // namespace
}  // namespace ggtwin
