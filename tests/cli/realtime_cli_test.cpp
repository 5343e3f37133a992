// tests/cli/realtime_cli_test.cpp — `--realtime` (cli/realtime_pacer.hpp): the pacing arithmetic step by step on a
// scripted clock, then real rodforge processes on the wall clock: a paced run takes at least its simulated time
// over the speed, writes the same results as an unpaced one, reports its lag in summary.json, stops at once on
// SIGINT while waiting, and is refused for a static analysis.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cli/realtime_pacer.hpp"
#include "tests/test_utils/background.hpp"
#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;
using rf::cli::RealtimePacer;
using ::testing::HasSubstr;
using ::testing::Not;
using Clock = RealtimePacer::Clock;

namespace {

// A clock that only moves when the test says so (compute) or when the pacer sleeps.
struct ScriptedClock {
  Clock::time_point now{};
  std::vector<Clock::time_point> sleeps;
  void advance(double s) { now += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }
  RealtimePacer pacer(double speed) {
    return RealtimePacer(
        speed, [this] { return now; },
        [this](Clock::time_point t) {
          sleeps.push_back(t);
          if (t > now) now = t;
        });
  }
};

double seconds_since(const ScriptedClock& c, Clock::time_point t0) {
  return std::chrono::duration<double>(c.now - t0).count();
}

nlohmann::json paced_summary(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in, nullptr, false);
}

std::string whole_file(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

const std::string kPacedSample = (rf::test::source_dir() / "samples/controllers/pendulum_pid.yaml").string();

}  // namespace

TEST(RealtimePacer, EarlyStepsWaitUntilDueAndLateOnesCountTheirLag) {
  ScriptedClock c;
  RealtimePacer p = c.pacer(1.0);
  const Clock::time_point t0 = c.now;
  p.release(0.0);  // the initial state starts the clock
  EXPECT_TRUE(p.started());
  EXPECT_EQ(p.report().steps, 0);

  c.advance(0.0004);  // a 1 ms step computed in 0.4 ms: waits 0.6 ms
  p.release(0.001);
  EXPECT_NEAR(seconds_since(c, t0), 0.001, 1e-12);
  EXPECT_EQ(p.report().late_steps, 0);
  EXPECT_EQ(p.report().final_lag, 0.0);

  c.advance(0.0025);  // computed in 2.5 ms: ready at 3.5 ms, due at 2 ms; no wait
  const size_t sleeps_before = c.sleeps.size();
  p.release(0.002);
  EXPECT_EQ(c.sleeps.size(), sleeps_before);
  EXPECT_NEAR(p.report().final_lag, 0.0015, 1e-12);
  EXPECT_EQ(p.report().late_steps, 1);

  c.advance(0.0001);  // ready at 3.6 ms, due at 3 ms: still 0.6 ms late
  p.release(0.003);
  c.advance(0.0001);  // ready at 3.7 ms, due at 4 ms: caught up, waits 0.3 ms
  p.release(0.004);
  EXPECT_NEAR(seconds_since(c, t0), 0.004, 1e-12);

  const rf::cli::RealtimeReport& r = p.report();
  EXPECT_EQ(r.steps, 4);
  EXPECT_EQ(r.late_steps, 2);
  EXPECT_NEAR(r.max_lag, 0.0015, 1e-12);
  EXPECT_NEAR(r.mean_lag, (0.0015 + 0.0006) / 4, 1e-12);
  EXPECT_EQ(r.final_lag, 0.0);
  EXPECT_NEAR(r.wall_seconds, 0.004, 1e-12);
  EXPECT_NEAR(r.compute_seconds, 0.0004 + 0.0025 + 0.0001 + 0.0001, 1e-12);
  EXPECT_NEAR(r.simulated_seconds, 0.004, 1e-15);
  EXPECT_THAT(r.line(), HasSubstr("2 of 4 steps late, lag up to 1.5 ms"));
  const nlohmann::json j = nlohmann::json::parse(r.json());
  EXPECT_EQ(j["late_steps"], 2);
  EXPECT_NEAR(j["max_lag_seconds"].get<double>(), 0.0015, 1e-9);
}

TEST(RealtimePacer, SpeedScalesTheDueTimesAndLongWaitsAreSlicedForTheStopFlag) {
  ScriptedClock c;
  RealtimePacer p = c.pacer(0.5);  // slow motion: 1 s of motion in 2 s
  const Clock::time_point t0 = c.now;
  p.release(0.0);
  p.release(0.2);  // due 0.4 s after the start, in slices of at most 50 ms
  EXPECT_NEAR(seconds_since(c, t0), 0.4, 1e-12);
  EXPECT_EQ(c.sleeps.size(), 8u);

  std::atomic<bool> stop{true};  // a signal arrived: the wait ends after the slice in progress
  p.release(1.0, &stop);
  EXPECT_NEAR(seconds_since(c, t0), 0.4, 1e-12);
  EXPECT_EQ(p.report().steps, 2);
}

TEST(RealtimeCli, PacedRunTakesItsSimulatedTimeAndWritesTheSameResults) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_realtime_cli_test", "paced");
  // The pendulum's 2 s of motion at 20 times real time: at least 0.1 s of wall time.
  const auto start = std::chrono::steady_clock::now();
  const rf::test::ProcessResult paced = rf::test::run_rodforge(
      "solve " + kPacedSample + " -o " + (dir / "paced").string() + " --realtime=20 --outputs csv");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(paced.exit_code, 0) << paced.output;
  EXPECT_GE(wall, 0.1);
  EXPECT_THAT(paced.output, HasSubstr("rodforge: real time x 20: 2 s of motion in "));
  const rf::test::ProcessResult free =
      rf::test::run_rodforge("solve " + kPacedSample + " -o " + (dir / "free").string() + " --outputs csv");
  ASSERT_EQ(free.exit_code, 0) << free.output;
  EXPECT_THAT(free.output, Not(HasSubstr("real time")));

  // Pacing only waits: every table is the unpaced run's, byte for byte.
  for (const char* table : {"nodes.csv", "joints.csv", "controllers.csv", "energy.csv"})
    EXPECT_EQ(whole_file(dir / "paced/tables" / table), whole_file(dir / "free/tables" / table)) << table;

  const nlohmann::json s = paced_summary(dir / "paced/summary.json");
  ASSERT_FALSE(s.is_discarded());
  ASSERT_TRUE(s.contains("realtime"));
  const nlohmann::json& r = s["realtime"];
  EXPECT_EQ(r["speed"], 20.0);
  EXPECT_EQ(r["steps"], s["steps"]);
  EXPECT_EQ(r["simulated_seconds"], 2.0);
  EXPECT_GE(r["wall_seconds"].get<double>(), 0.1);
  EXPECT_LE(r["compute_seconds"].get<double>(), r["wall_seconds"].get<double>());
  EXPECT_LE(r["late_steps"].get<int>(), r["steps"].get<int>());
  EXPECT_GE(r["max_lag_seconds"].get<double>(), r["mean_lag_seconds"].get<double>());
  EXPECT_FALSE(paced_summary(dir / "free/summary.json").contains("realtime"));
  fs::remove_all(dir);
}

TEST(RealtimeCli, SigintDuringASlowMotionWaitStopsTheRunWithItsLag) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_realtime_cli_test", "sigint");
  const fs::path out = dir / "out";
  // A hundredth of real time: the 2 s run would take 200 s; the first 10 ms of motion take 1 s.
  rf::test::Background run({"solve", kPacedSample, "-o", out.string(), "--realtime=0.01", "--outputs", "csv"},
                           dir / "run.log");
  ASSERT_GT(run.pid(), 0);
  // Solving has begun once the run has announced its size; a second later it is waiting between steps.
  ASSERT_TRUE(rf::test::eventually(
      [&] { return whole_file(dir / "run.log").find("this run stores") != std::string::npos || !run.running(); }));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ASSERT_TRUE(run.running()) << whole_file(dir / "run.log");
  const auto signalled = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(run.pid(), SIGINT), 0);
  EXPECT_EQ(run.wait(), 128 + SIGINT);
  // The wait is sliced at 50 ms: the stop does not wait for the next step's due time (1 ms of motion = 0.1 s).
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count(), 60.0);
  const std::string log = whole_file(dir / "run.log");
  EXPECT_THAT(log, HasSubstr("stopped by SIGINT"));
  EXPECT_THAT(log, HasSubstr("rodforge: real time x 0.01: "));
  const nlohmann::json s = paced_summary(out / "summary.json");
  ASSERT_FALSE(s.is_discarded());
  EXPECT_EQ(s["status"], "interrupted");
  ASSERT_TRUE(s.contains("realtime"));
  EXPECT_GT(s["realtime"]["steps"].get<int>(), 0);
  EXPECT_LT(s["realtime"]["simulated_seconds"].get<double>(), 2.0);
  fs::remove_all(dir);
}

TEST(RealtimeCli, StaticAnalysisAndANonPositiveSpeedAreRefused) {
  const std::string cantilever = (rf::test::source_dir() / "samples/benchmarks/cantilever_tip_load.yaml").string();
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_realtime_cli_test", "refused");
  const rf::test::ProcessResult statics =
      rf::test::run_rodforge("solve " + cantilever + " -o " + (dir / "a").string() + " --realtime");
  EXPECT_EQ(statics.exit_code, 2) << statics.output;
  EXPECT_THAT(statics.output, HasSubstr(cantilever + ": --realtime paces a dynamic analysis; this model's analysis "
                                                     "is static"));
  EXPECT_FALSE(fs::exists(dir / "a" / "summary.json"));
  for (const char* speed : {"0", "-1", "fast"}) {
    const rf::test::ProcessResult bad =
        rf::test::run_rodforge("solve " + kPacedSample + " -o " + (dir / "b").string() + " --realtime=" + speed);
    EXPECT_NE(bad.exit_code, 0) << speed;
    EXPECT_THAT(bad.output, HasSubstr("--realtime")) << speed;
    EXPECT_FALSE(fs::exists(dir / "b" / "summary.json")) << speed;
  }
  fs::remove_all(dir);
}
