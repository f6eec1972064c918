#include "ggtwin/hw/periodic_thread.h"

#include <exception>

namespace ggtwin::hw {

PeriodicThread::~PeriodicThread() { stop(); }

void PeriodicThread::start(double rate_hz, std::function<void()> tick) {
  stop();
  tick_ = std::move(tick);
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = false;
    error_.clear();
  }
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(1.0 / rate_hz));
  running_ = true;
  thread_ = std::thread([this, period] { run(period); });
}

void PeriodicThread::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

std::string PeriodicThread::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void PeriodicThread::run(std::chrono::nanoseconds period) {
  auto next = std::chrono::steady_clock::now();
  for (;;) {
    try {
      tick_();
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
    }
    ++ticks_;
    next += period;
    // A late tick (loaded machine) is not made up for: the next one keeps the period.
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::unique_lock lock(mutex_);
    if (wake_.wait_until(lock, next, [this] { return stop_requested_; })) return;
  }
}

}  // namespace ggtwin::hw
