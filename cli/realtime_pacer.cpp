// cli/realtime_pacer.cpp — `--realtime` pacing and lag statistics (realtime_pacer.hpp).
#include "cli/realtime_pacer.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace rf::cli {

namespace {

double seconds(RealtimePacer::Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

// Lags in ms with three significant digits: a late step is usually a fraction of a millisecond late.
std::string ms(double s) { return format("%.3g ms", s * 1e3); }

}  // namespace

std::string RealtimeReport::json() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"speed\": %.17g, \"steps\": %d, \"late_steps\": %d, \"max_lag_seconds\": %.6g, "
                "\"mean_lag_seconds\": %.6g, \"final_lag_seconds\": %.6g, \"compute_seconds\": %.6g, "
                "\"wall_seconds\": %.6g, \"simulated_seconds\": %.17g}",
                speed, steps, late_steps, max_lag, mean_lag, final_lag, compute_seconds, wall_seconds,
                simulated_seconds);
  return buf;
}

std::string RealtimeReport::line() const {
  std::string out = "real time";
  if (speed != 1.0) out += format(" x %g", speed);
  out += ": " + format("%.4g", simulated_seconds) + " s of motion in " + format("%.4g", wall_seconds) + " s; ";
  out += std::to_string(late_steps) + " of " + std::to_string(steps) + " steps late";
  if (late_steps > 0) out += ", lag up to " + ms(max_lag) + " (mean " + ms(mean_lag) + ", last " + ms(final_lag) + ")";
  if (wall_seconds > 0.0)
    out += "; computing " + format("%.0f", 100.0 * compute_seconds / wall_seconds) + " % of the time";
  return out;
}

RealtimePacer::RealtimePacer(double speed, std::function<Clock::time_point()> now,
                             std::function<void(Clock::time_point)> sleep_until)
    : now_(std::move(now)), sleep_until_(std::move(sleep_until)) {
  if (!sleep_until_) sleep_until_ = [](Clock::time_point t) { std::this_thread::sleep_until(t); };
  report_.speed = speed;
}

void RealtimePacer::start(double t0) {
  start_ = now_();
  t0_ = t0;
  started_ = true;
}

void RealtimePacer::release(double t, const std::atomic<bool>* stop) {
  if (!started_) {
    start(t);
    return;
  }
  const Clock::time_point ready = now_();
  const auto due =
      start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t - t0_) / report_.speed));
  const double lag = std::max(0.0, seconds(ready - due));
  RealtimeReport& r = report_;
  ++r.steps;
  if (ready > due) ++r.late_steps;
  r.max_lag = std::max(r.max_lag, lag);
  lag_sum_ += lag;
  r.mean_lag = lag_sum_ / r.steps;
  r.final_lag = lag;
  r.simulated_seconds = t - t0_;
  Clock::time_point released = ready;
  if (ready < due) {
    const auto slice = std::chrono::milliseconds(50);
    while (released < due && !(stop && stop->load())) {
      sleep_until_(std::min(due, released + slice));
      released = now_();
    }
    waited_ += seconds(released - ready);
  }
  r.wall_seconds = seconds(released - start_);
  r.compute_seconds = r.wall_seconds - waited_;
}

}  // namespace rf::cli
