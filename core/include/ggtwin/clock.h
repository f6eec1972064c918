// One clock interface for controllers: simulated time in the twin (advanced by the
// world's steps), steady wall time on hardware. Same controller code runs on both.
#pragma once

#include <atomic>

namespace ggtwin {

class Clock {
 public:
  virtual ~Clock();
  // Seconds since the clock's epoch (start of the run).
  [[nodiscard]] virtual double now_s() const = 0;
  // Whether time only moves when someone advances it (simulation).
  [[nodiscard]] virtual bool simulated() const = 0;
};

// Simulated time: advanced explicitly by the world in fixed steps.
class SimClock final : public Clock {
 public:
  [[nodiscard]] double now_s() const override;
  [[nodiscard]] bool simulated() const override { return true; }
  void advance(double dt_s);
  void reset(double t_s = 0.0);

 private:
  std::atomic<double> t_s_{0.0};
};

// Monotonic wall time from std::chrono::steady_clock, zero at construction.
class SteadyClock final : public Clock {
 public:
  SteadyClock();
  [[nodiscard]] double now_s() const override;
  [[nodiscard]] bool simulated() const override { return false; }

 private:
  long long epoch_ns_;
};

}  // namespace ggtwin
