// cli/realtime_pacer.hpp — `--realtime`: holds a dynamic solve back to the wall clock (simulated time at `speed`
// times real time) and measures how late each step's result was against its due time.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace rf::cli {

/// How a paced run kept to the clock. A step is due at start + t / speed; its lag is how much later its result
/// (the frame written) was ready, 0 when it was early and waited.
struct RealtimeReport {
  double speed = 1.0;            // simulated seconds per wall second
  int steps = 0;                 // accepted steps paced (the initial state not counted)
  int late_steps = 0;            // steps ready after their due time
  double max_lag = 0.0;          // [s]
  double mean_lag = 0.0;         // [s] over all steps, early ones counting 0
  double final_lag = 0.0;        // [s] of the last step
  double compute_seconds = 0.0;  // [s] wall time spent computing (not waiting) since the start
  double wall_seconds = 0.0;     // [s] from the start to the last step's release
  double simulated_seconds = 0.0;

  /// summary.json's "realtime" object.
  std::string json() const;
  /// One line for stderr: wall and simulated time, lag, late steps and the margin (compute / wall).
  std::string line() const;
};

class RealtimePacer {
 public:
  using Clock = std::chrono::steady_clock;
  /// `now` and `sleep_until` are the clock's, replaceable so that the arithmetic is testable step by step.
  explicit RealtimePacer(double speed, std::function<Clock::time_point()> now = Clock::now,
                         std::function<void(Clock::time_point)> sleep_until = nullptr);

  /// The clock starts: simulated time t0 is due now (the initial state, before the first step).
  void start(double t0);
  /// The state at simulated time t is ready: records its lag, then waits until it is due. The wait is cut into
  /// slices of at most 50 ms and ends early once `stop` holds true (SIGINT during a slow-motion run).
  void release(double t, const std::atomic<bool>* stop = nullptr);
  bool started() const { return started_; }
  const RealtimeReport& report() const { return report_; }

 private:
  std::function<Clock::time_point()> now_;
  std::function<void(Clock::time_point)> sleep_until_;
  Clock::time_point start_{};
  double t0_ = 0.0;
  bool started_ = false;
  double lag_sum_ = 0.0;
  double waited_ = 0.0;
  RealtimeReport report_;
};

}  // namespace rf::cli
