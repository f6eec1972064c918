// Helpers shared by the ggcnn_io tests: scratch directories, raw file bytes, shared
// data look-ups that skip politely, and exception-message checks.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggcnn_io_test {

// A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("ggcnn_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // Names of the directory's entries, for "nothing else was left behind" checks.
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      names.push_back(e.path().filename().string());
    }
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Calls f(), which must throw E; returns the message.
template <typename E, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return {};
}

}  // namespace ggcnn_io_test

// Finds `relative` under the shared data directory or skips the test.
#define GGCNN_IO_REQUIRE_SHARED(var, relative)                                                 \
  const std::optional<std::filesystem::path> var##_found = ggtwin::find_shared_data(relative); \
  if (!var##_found) {                                                                          \
    GGTWIN_SKIP_MISSING_DATA("shared data " << (relative) << " not found under "               \
                                            << ggtwin::shared_data_dir()                       \
                                            << " (set GGTWIN_SHARED_DATA)");                   \
  }                                                                                            \
  const std::filesystem::path var = *var##_found
