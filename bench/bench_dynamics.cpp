// bench/bench_dynamics.cpp — speed of the Lie-group generalized-alpha integrator: the soft cantilever of
// issue 3 (20 elements, section mass diag(0.1 x3, 1e-4 x3), stiffness diag(1e6 x3, 1 x3), L = 1 m,
// clamped horizontally) over 1 s under gravity, with the step that keeps its tip within 0.5 % of a
// converged reference (80 elements, 1 ms); the heavy top; the GRM of samples/grm/. Release build:
//   build/bench/bench_dynamics --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "solver/dynamic_solver.hpp"
#include "model/compile_model.hpp"

namespace {

rf::solver::Model compile(const std::string& yaml) {
  rf::DiagnosticSink sink;
  const auto spec = rf::model::read_spec_from_string(yaml, "bench.yaml", sink);
  auto m = rf::model::compile_model(spec, sink);
  if (sink.has_errors()) throw std::runtime_error(sink.format_all());
  return m;
}

std::string cantilever(int elements) {
  return "beams:\n  - name: rod\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: " + std::to_string(elements) +
         "\n    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1, "
         "rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}\nsupports: [{point: rod.start, type: clamp}]\n"
         "loads: [{type: gravity, value: [0, 0, -9.81]}]\n";
}

rf::Vec3 tip(const rf::solver::Model& m, const rf::solver::DynamicResult& r) {
  for (const auto& p : m.points)
    if (p.name == "rod.end") return rf::solver::point_pose(m, r.X_WN, p).p;
  return rf::Vec3::Zero();
}

void BM_SoftCantileverOneSecond(benchmark::State& state) {
  const double h = 1e-3 * static_cast<double>(state.range(0));
  const double tol = std::pow(10.0, -static_cast<double>(state.range(1)));
  const auto m = compile(cantilever(20));
  static const rf::Vec3 reference = [] {
    const auto fine = compile(cantilever(80));
    rf::solver::DynamicOptions o;
    o.duration = 1.0;
    o.step = 1e-3;
    o.tolerance = 1e-10;
    return tip(fine, rf::solver::solve_dynamic(fine, o));
  }();
  rf::solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = h;
  o.tolerance = tol;
  o.rho_inf = 0.1 * static_cast<double>(state.range(2));
  rf::solver::DynamicResult r;
  for (auto _ : state) {
    r = rf::solver::solve_dynamic(m, o);
    benchmark::DoNotOptimize(r.X_WN.data());
  }
  state.counters["steps"] = r.steps;
  state.counters["iterations"] = r.newton_iterations;
  state.counters["factorizations"] = r.factorizations;
  state.counters["tip_error_%L"] = 100.0 * (tip(m, r) - reference).norm();
}
// Args: step [ms], -log10(Newton tolerance), 10 rho_inf.
BENCHMARK(BM_SoftCantileverOneSecond)
    ->Args({5, 8, 9})->Args({10, 8, 9})->Args({10, 5, 9})->Args({10, 6, 7})->Args({10, 8, 7})->Args({10, 6, 5})
    ->Args({20, 6, 7})
    ->Unit(benchmark::kMillisecond);

void BM_HeavyTopOneSecond(benchmark::State& state) {
  const auto m = compile(R"(rigid_bodies:
  - {name: top, mass: 15.0, inertia: [0.234375, 0.46875, 0.234375], position: [0, 1, 0],
     reference_point: [0, 0, 0], angular_velocity: [0, 150, -4.61538]}
supports: [{point: top, type: pin}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)");
  rf::solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = 1e-3;
  rf::solver::DynamicResult r;
  for (auto _ : state) r = rf::solver::solve_dynamic(m, o);
  state.counters["steps"] = r.steps;
  state.counters["iterations"] = r.newton_iterations;
  state.counters["factorizations"] = r.factorizations;
}
BENCHMARK(BM_HeavyTopOneSecond)->Unit(benchmark::kMillisecond);

// The paper's generic robotic mechanism (samples/grm/, three variants), 1 s of motion; the tip error is
// against the same variant at a quarter of the step.
void BM_GrmOneSecond(benchmark::State& state) {
  static const char* kVariants[] = {"grm_rigid_joints", "grm_flexible_joints", "grm_flexible_damped_joints"};
  const std::string file = std::string(RODFORGE_SOURCE_DIR) + "/samples/grm/" + kVariants[state.range(0)] + ".yaml";
  rf::DiagnosticSink sink;
  const auto spec = rf::model::read_spec(file, sink);
  const auto m = rf::model::compile_model(spec, sink);
  if (sink.has_errors()) throw std::runtime_error(sink.format_all());
  rf::solver::DynamicOptions o;
  o.duration = 1.0;
  o.rho_inf = spec.analysis.dynamics.rho_inf;
  o.tolerance = spec.analysis.dynamics.tolerance;
  o.step = 1e-3 * static_cast<double>(state.range(1));
  auto tip_of = [&](const rf::solver::DynamicResult& r) {
    for (const auto& p : m.points)
      if (p.name == "tip_c.end") return rf::solver::point_pose(m, r.X_WN, p).p;
    return rf::Vec3(rf::Vec3::Zero());
  };
  rf::solver::DynamicOptions fine = o;
  fine.step = o.step / 4;
  const rf::Vec3 reference = tip_of(rf::solver::solve_dynamic(m, fine));
  rf::solver::DynamicResult r;
  for (auto _ : state) {
    r = rf::solver::solve_dynamic(m, o);
    benchmark::DoNotOptimize(r.X_WN.data());
  }
  state.counters["steps"] = r.steps;
  state.counters["iterations"] = r.newton_iterations;
  state.counters["factorizations"] = r.factorizations;
  state.counters["tip_vs_h/4_mm"] = 1e3 * (tip_of(r) - reference).norm();
}
// Args: variant (0 rigid, 1 flexible, 2 flexible damped), step [ms].
BENCHMARK(BM_GrmOneSecond)
    ->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})->Args({2, 1})->Args({2, 2})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
