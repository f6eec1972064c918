// TrialLog: whole jobs survive a kill at any point; torn or incomplete tails go.
#include "ggtwin/trial_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "ggtwin/error.h"

namespace ggtwin {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ggtwin_trial_log_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir / "trials.jsonl";
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TrialLog, AppendedJobsAreResumedWhole) {
  const auto f = fresh_file("whole");
  {
    TrialLog log(f);
    EXPECT_TRUE(log.resumed().empty());
    log.append_job({R"({"job":0,"job_lines":1,"success":true})"});
    log.append_job({R"({"job":1,"job_lines":2,"a":1})", R"({"job":1,"job_lines":2,"a":2})"});
  }
  TrialLog again(f);
  ASSERT_EQ(again.resumed().size(), 2u);
  EXPECT_EQ(again.resumed().at(1).size(), 2u);
}

TEST(TrialLog, TornTailAndIncompleteJobAreDropped) {
  const auto f = fresh_file("torn");
  {
    std::ofstream out(f);
    out << R"({"job":0,"job_lines":1,"x":0})"
        << "\n"
        << R"({"job":2,"job_lines":2,"x":1})"
        << "\n"                              // its second line never came
        << R"({"job":1,"job_lines":1,"x")";  // cut mid-write
  }
  TrialLog log(f);
  ASSERT_EQ(log.resumed().size(), 1u);
  EXPECT_TRUE(log.resumed().count(0));
  EXPECT_EQ(slurp(f), std::string(R"({"job":0,"job_lines":1,"x":0})") + "\n");
  log.append_job({R"({"job":1,"job_lines":1})"});
  EXPECT_EQ(slurp(f), std::string(R"({"job":0,"job_lines":1,"x":0})") + "\n" +
                          R"({"job":1,"job_lines":1})" + "\n");
}

TEST(TrialLog, JobsAppendedFromSeveralThreadsAreEachWholeOnResume) {
  const auto f = fresh_file("threads");
  {
    TrialLog log(f);
    std::vector<std::thread> writers;
    for (int t = 0; t < 4; ++t) {
      writers.emplace_back([&log, t] {
        for (int k = 0; k < 25; ++k) {
          const std::string job = std::to_string(t * 25 + k);
          log.append_job({R"({"job":)" + job + R"(,"job_lines":2,"part":1})",
                          R"({"job":)" + job + R"(,"job_lines":2,"part":2})"});
        }
      });
    }
    for (auto& w : writers) w.join();
  }
  const TrialLog again(f);
  ASSERT_EQ(again.resumed().size(), 100u);
  for (const auto& [job, lines] : again.resumed()) {
    ASSERT_EQ(lines.size(), 2u) << "job " << job;
    EXPECT_NE(lines[0].find("\"part\":1"), std::string::npos) << "job " << job << " interleaved";
    EXPECT_NE(lines[1].find("\"part\":2"), std::string::npos) << "job " << job << " interleaved";
  }
}

TEST(TrialLog, ForeignFileIsRefusedWithItsLine) {
  const auto f = fresh_file("foreign");
  {
    std::ofstream out(f);
    out << R"({"job":0,"job_lines":1})"
        << "\n"
        << "hello\n";
  }
  try {
    TrialLog log(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trials.jsonl:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ggtwin
