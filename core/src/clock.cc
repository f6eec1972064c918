#include "ggtwin/clock.h"

#include <chrono>

namespace ggtwin {

Clock::~Clock() = default;

double SimClock::now_s() const { return t_s_.load(std::memory_order_acquire); }

void SimClock::advance(double dt_s) {
  // Single writer (the world's step); readers only load.
  t_s_.store(t_s_.load(std::memory_order_relaxed) + dt_s, std::memory_order_release);
}

void SimClock::reset(double t_s) { t_s_.store(t_s, std::memory_order_release); }

namespace {
long long steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

SteadyClock::SteadyClock() : epoch_ns_(steady_ns()) {}

double SteadyClock::now_s() const { return static_cast<double>(steady_ns() - epoch_ns_) * 1e-9; }

}  // namespace ggtwin
