// bench/bench_simulation_step.cpp — one rodforge::Simulation::step() of the GRM (samples/grm/, rigid joints, the
// sample's 1 ms step): the library's step, against which bench/python_step_overhead.py times the Python module's
// step() on the same model. Each benchmark iteration steps a fresh simulation through its 1 s (1000 steps); the
// counter is the time per step. Release build, from the repository root:
//   build/bench/bench_simulation_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "rodforge/simulation.hpp"

namespace {

void BM_SimulationStepGrm(benchmark::State& state) {
  const std::string file = std::string(RODFORGE_SOURCE_DIR) + "/samples/grm/grm_rigid_joints.yaml";
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto sim = std::make_unique<rodforge::Simulation>(file);
    state.ResumeTiming();
    while (sim->step()) ++steps;
    state.PauseTiming();
    sim.reset();
    state.ResumeTiming();
  }
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
  // Seconds per step (printed with an SI prefix: 60u = 60 us).
  state.counters["s_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulationStepGrm)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
