#include "ggtwin/progress_meter.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace ggtwin {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buf[64];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld h %02lld min", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lld min %02lld s", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld s", s);
  }
  return buf;
}

ProgressMeter::ProgressMeter(std::ostream& out, std::string label, std::int64_t total,
                             std::int64_t already_done)
    : out_(out),
      label_(std::move(label)),
      total_(total),
      start_done_(already_done),
      done_(already_done),
      // Only std::cerr on a terminal is redrawn in place; files and pipes get lines.
      tty_(&out == &std::cerr && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressMeter::update(std::int64_t done, const std::string& note) {
  std::lock_guard lock(mutex_);
  done_ = done;
  note_ = note;
  const auto now = std::chrono::steady_clock::now();
  const double since_s = std::chrono::duration<double>(now - last_draw_).count();
  if (since_s >= (tty_ ? 0.2 : 5.0)) draw(false);
}

void ProgressMeter::finish(const std::string& note) {
  std::lock_guard lock(mutex_);
  if (!note.empty()) note_ = note;
  draw(true);
}

void ProgressMeter::draw(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  last_draw_ = now;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed_s > 0 ? static_cast<double>(done_ - start_done_) / elapsed_s : 0.0;
  const double eta_s = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
  constexpr int kBar = 24;
  const int filled =
      total_ > 0 ? static_cast<int>(kBar * static_cast<double>(done_) / static_cast<double>(total_))
                 : 0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBar, '.');
  char line[256];
  std::snprintf(line, sizeof line, "%s [%s] %lld/%lld  %.2f/s  %s %s", label_.c_str(), bar.c_str(),
                static_cast<long long>(done_), static_cast<long long>(total_), rate,
                final_line ? "took" : "ETA",
                format_duration(final_line ? elapsed_s : eta_s).c_str());
  std::string text = line;
  if (!note_.empty()) text += "  " + note_;
  if (tty_) {
    out_ << "\r" << text << "\033[K";
    if (final_line) out_ << "\n";
  } else {
    out_ << text << "\n";
  }
  out_.flush();
}

}  // namespace ggtwin
