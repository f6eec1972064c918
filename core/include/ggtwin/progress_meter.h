// Progress of long work on a terminal (or a log): done/total, rate, ETA and a
// caller's note, redrawn in place on a TTY, a line every few seconds otherwise.
// Thread-safe: workers may call update() concurrently.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <ostream>
#include <string>

namespace ggtwin {

class ProgressMeter {
 public:
  // `already_done` counts work finished before (a resumed run): it shows in done/total
  // but not in the rate.
  ProgressMeter(std::ostream& out, std::string label, std::int64_t total,
                std::int64_t already_done = 0);
  // Sets the number done and the note (e.g. "success 9/12"); redraws if due.
  void update(std::int64_t done, const std::string& note = {});
  // Final redraw and newline.
  void finish(const std::string& note = {});

 private:
  void draw(bool final_line);
  std::ostream& out_;
  std::string label_;
  std::int64_t total_, start_done_, done_ = 0;
  std::string note_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

// "1 h 02 min", "3 min 20 s", "12 s".
std::string format_duration(double seconds);

}  // namespace ggtwin
