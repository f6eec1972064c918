// The build tree's plugins cover every role a scenario has.
#include <gtest/gtest.h>

#include "ggtwin/plugin_registry.h"

namespace ggtwin {
namespace {

TEST(PluginRegistry, FindsEveryRoleInTheBuildTree) {
  const PluginRegistry r = PluginRegistry::discover();
  for (PluginKind k : kAllPluginKinds) {
    EXPECT_FALSE(r.names_of_kind(k).empty()) << "no " << to_string(k) << " plugin found";
  }
}

}  // namespace
}  // namespace ggtwin
