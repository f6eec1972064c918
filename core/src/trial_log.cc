#include "ggtwin/trial_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"

namespace ggtwin {

TrialLog::TrialLog(std::filesystem::path file) : file_(std::move(file)) {
  std::map<std::int64_t, std::vector<std::string>> found;
  std::map<std::int64_t, std::int64_t> expected;
  bool rewrite = false;
  if (std::filesystem::exists(file_)) {
    std::ifstream in(file_, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::size_t pos = 0;
    int line_no = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      ++line_no;
      if (nl == std::string::npos) {  // torn tail: the write that was cut short
        rewrite = true;
        break;
      }
      const std::string line = text.substr(pos, nl - pos);
      pos = nl + 1;
      if (line.empty()) continue;
      const auto j = nlohmann::json::parse(line, nullptr, false);
      // "job" an index and "job_lines" a count: anything else is not a line this log wrote.
      if (j.is_discarded() || !j.is_object() || !j.contains("job") || !j.contains("job_lines") ||
          !j["job"].is_number_integer() || !j["job_lines"].is_number_integer() ||
          j["job_lines"].get<std::int64_t>() < 1) {
        throw InputError(file_.string() + ":" + std::to_string(line_no) +
                         ": not a trial record of ggtwin (move the file away to start afresh)");
      }
      const auto job = j["job"].get<std::int64_t>();
      found[job].push_back(line);
      expected[job] = j["job_lines"].get<std::int64_t>();
    }
  }
  for (auto& [job, lines] : found) {
    if (static_cast<std::int64_t>(lines.size()) == expected[job]) {
      resumed_[job] = std::move(lines);
    } else {
      rewrite = true;
    }
  }
  if (rewrite) {
    std::string kept;
    for (const auto& [job, lines] : resumed_)
      for (const auto& l : lines) kept += l + "\n";
    write_text_atomically(file_, kept);
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("cannot open " + file_.string() + ": " + std::strerror(errno));
}

TrialLog::~TrialLog() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialLog::append_job(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  std::lock_guard lock(mutex_);
  // A write cut short (disk full, file size limit) is undone, so the file keeps whole
  // jobs only, as if this one had never been begun.
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      if (before >= 0 && ::ftruncate(fd_, before) != 0) {
        throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(err) +
                                 "; its last job is torn (a resume drops it)");
      }
      throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace ggtwin
