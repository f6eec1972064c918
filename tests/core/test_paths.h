// Where the tests find what the build made.
#pragma once

#include <filesystem>
#include <string>

namespace ggtwin::test {

inline std::filesystem::path build_dir() { return GGTWIN_TEST_BINARY_DIR; }
inline std::filesystem::path test_plugin(const std::string& name) {
  return std::filesystem::path(GGTWIN_TEST_PLUGIN_DIR) / ("libggtwin_plugin_test_" + name + ".so");
}
inline std::filesystem::path ggtwin_exe() { return build_dir() / "bin" / "ggtwin"; }

// A fresh folder under the build tree for one test's files.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto d = build_dir() / "tests" / "scratch" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace ggtwin::test
