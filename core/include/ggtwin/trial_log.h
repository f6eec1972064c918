// DIR/trials.jsonl: one JSON object per finished attempt, appended as work completes.
// Attempts are grouped in jobs (one attempt, or one clutter run of several); a job's
// lines go to the file in one write, each carrying "job" and "job_lines", so a run
// killed at any moment leaves whole jobs plus at most one torn tail, which reopening
// drops. A resumed run skips the jobs already complete: none lost, none repeated.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ggtwin {

class TrialLog {
 public:
  // Opens `file`, creating it; keeps the complete jobs already there (rewriting the
  // file atomically without a torn or incomplete tail). A line that is not JSON, or
  // lacks "job"/"job_lines", is an InputError naming the line.
  explicit TrialLog(std::filesystem::path file);
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;
  ~TrialLog();

  // Complete jobs found on opening, by job index: their lines, in file order.
  [[nodiscard]] const std::map<std::int64_t, std::vector<std::string>>& resumed() const {
    return resumed_;
  }
  // Appends a job's lines (compact JSON objects without newlines), in one write, and
  // flushes to the OS. Thread-safe.
  void append_job(const std::vector<std::string>& lines);
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::map<std::int64_t, std::vector<std::string>> resumed_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace ggtwin
