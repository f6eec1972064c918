// A plugin-owned thread calling `tick` at a fixed rate (the Mico's controller wants a
// velocity every 10 ms), plus the watchdog value it sends: the latest command while it
// is fresh, zero once the stream of commands stops.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace ggtwin::hw {

class PeriodicThread {
 public:
  PeriodicThread() = default;
  PeriodicThread(const PeriodicThread&) = delete;
  PeriodicThread& operator=(const PeriodicThread&) = delete;
  ~PeriodicThread();

  // Starts calling `tick` every 1/rate_hz s (deadline-based, no drift). An exception
  // from tick is kept (see error()) and the thread goes on ticking.
  void start(double rate_hz, std::function<void()> tick);
  // Stops and joins; safe to call twice. `tick` is never running once this returns.
  void stop();
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] std::uint64_t ticks() const { return ticks_; }
  // The latest tick error, empty when none.
  [[nodiscard]] std::string error() const;

 private:
  void run(std::chrono::nanoseconds period);
  std::thread thread_;
  std::function<void()> tick_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> ticks_{0};
  std::string error_;
};

// The latest command and when it came; `get` returns it while younger than the
// timeout and `fallback` after (a watchdog for command streams).
template <class T>
class FreshCommand {
 public:
  FreshCommand(T fallback, double timeout_s) : fallback_(fallback), value_(fallback) {
    set_timeout(timeout_s);
  }
  void set_timeout(double timeout_s) {
    std::lock_guard lock(mutex_);
    timeout_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(timeout_s));
  }
  void set(const T& value) {
    std::lock_guard lock(mutex_);
    value_ = value;
    stamp_ = std::chrono::steady_clock::now();
  }
  // Forgets the command now (stop()).
  void reset() {
    std::lock_guard lock(mutex_);
    value_ = fallback_;
    stamp_ = {};
  }
  // The value to send now, and whether it is the fresh command (not the fallback).
  T get(bool* fresh = nullptr) const {
    std::lock_guard lock(mutex_);
    const bool ok = stamp_ != std::chrono::steady_clock::time_point{} &&
                    std::chrono::steady_clock::now() - stamp_ <= timeout_;
    if (fresh != nullptr) *fresh = ok;
    return ok ? value_ : fallback_;
  }

 private:
  mutable std::mutex mutex_;
  T fallback_;
  T value_;
  std::chrono::steady_clock::time_point stamp_{};
  std::chrono::steady_clock::duration timeout_{};
};

}  // namespace ggtwin::hw
