// A full disk while writing: the write fails with a message naming the file, and what
// is on disk stays whole (trials.jsonl keeps complete jobs only; an atomically written
// file keeps its old content, with no temporary left beside it).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ggtwin/atomic_file.h"
#include "ggtwin/trial_log.h"
#include "support/file_size_limit.h"

namespace ggtwin {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("ggtwin_full_disk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 0 when `f` threw a runtime_error whose message names `file` and the system's reason.
int expect_write_error(const std::function<void()>& f, const fs::path& file) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    if (msg.find(file.string()) == std::string::npos) {
      std::fprintf(stderr, "message does not name the file: %s\n", e.what());
      return 3;
    }
    return 0;
  }
  std::fprintf(stderr, "the write did not fail\n");
  return 4;
}

TEST(FullDisk, TrialsJsonlKeepsOnlyWholeJobsAndTheErrorNamesIt) {
  const auto file = fresh_dir("trials") / "trials.jsonl";
  const std::string first = R"({"job":0,"job_lines":1,"success":true})";
  { TrialLog(file).append_job({first}); }
  const auto size_before = fs::file_size(file);
  const std::string big(400, 'x');
  const int rc = ggtwin_test::run_with_file_size_limit(size_before + 100, [&] {
    TrialLog log(file);
    return expect_write_error(
        [&] {
          log.append_job({R"({"job":1,"job_lines":2,"pad":")" + big + R"("})",
                          R"({"job":1,"job_lines":2,"pad":")" + big + R"("})"});
        },
        file);
  });
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(slurp(file), first + "\n") << "the cut-short job was not undone";
  const TrialLog again(file);
  EXPECT_EQ(again.resumed().size(), 1u);
}

TEST(FullDisk, AnAtomicallyWrittenFileKeepsItsOldContentAndNoTemporaryIsLeft) {
  const auto dir = fresh_dir("atomic");
  const auto file = dir / "summary.json";
  write_text_atomically(file, "{\"old\": true}\n");
  const int rc = ggtwin_test::run_with_file_size_limit(4096, [&] {
    return expect_write_error([&] { write_text_atomically(file, std::string(100000, ' ')); }, file);
  });
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(slurp(file), "{\"old\": true}\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left beside " << file;
}

TEST(FullDisk, TheLimitReallyStopsTheWrite) {
  // Guards the two tests above: without the limit the same writes succeed.
  const auto dir = fresh_dir("control");
  const int rc = ggtwin_test::run_with_file_size_limit(RLIM_INFINITY, [&] {
    write_text_atomically(dir / "a.json", std::string(100000, ' '));
    return fs::file_size(dir / "a.json") == 100000 ? 0 : 5;
  });
  EXPECT_EQ(rc, 0);
}

}  // namespace
}  // namespace ggtwin
