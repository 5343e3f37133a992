// bench/bench_modal.cpp — speed of modal analysis: the first 10 modes of a clamped slender beam (L/r = 100) of 200
// and 2000 elements, of 10 to 60 elements by each method (where the automatic choice switches), and of the GRM sample
// (samples/grm/: undamped and with its joint dampers), and the damped roots of the beam on a sprung, damped hinge of
// 200 and 2000 elements (shift-invert on the first-order system). Release build, from the repository root:
//   build/bench/bench_modal --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/modal_analysis.hpp"

namespace {

// A beam of length 1 m: EI = 1 N m^2, EA = 1e4 N (r = 0.01 m), GA = EA / 2.6, mu = 1 kg/m, clamped at its start, or
// held there by `root` (a model file's supports or joints).
rf::solver::Model slender_cantilever(int elements,
                                     const std::string& root = "supports: [{point: rod.start, type: clamp}]\n") {
  const std::string yaml =
      "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: " + std::to_string(elements) +
      ",\n     section: {EA: 1.0e4, GA2: 3.85e3, GA3: 3.85e3, GJ: 0.77, EI2: 1.0, EI3: 1.0, "
      "mass_per_length: 1.0, rotary_inertia: [2.0e-4, 1.0e-4, 1.0e-4]}}\n" +
      root;
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = rf::model::read_spec_from_string(yaml, "bench.yaml", sink);
  rf::solver::Model m;
  if (!sink.has_errors()) m = rf::model::compile_model(spec, sink);
  if (sink.has_errors()) throw std::runtime_error(sink.format_all());
  return m;
}

void BM_Modes(benchmark::State& state) {
  const rf::solver::Model m = slender_cantilever(static_cast<int>(state.range(0)));
  const rf::solver::State about = rf::solver::make_state(m);
  rf::solver::ModalOptions o;
  o.n_modes = 10;
  o.method = static_cast<rf::solver::ModalOptions::Method>(state.range(1));
  rf::solver::ModalResult r;
  for (auto _ : state) {
    r = rf::solver::modal_analysis(m, about, o);
    benchmark::DoNotOptimize(r.modes.data());
  }
  state.counters["elements"] = m.n_elements;
  state.counters["dofs"] = r.n_dof;
  state.counters["dense"] = r.dense;
  state.counters["restarts"] = r.iterations;
  state.counters["f1_Hz"] = r.modes[0].frequency;
  // The lowest eigenvalue over its stiffness scale, against the zero tolerance (1e-11).
  state.counters["w1^2/scale"] = r.modes[0].eigenvalue / r.modes[0].stiffness_scale;
}
// Arguments: elements, method (0 automatic, 1 dense, 2 shift-invert).
BENCHMARK(BM_Modes)
    ->Args({10, 1})
    ->Args({10, 2})
    ->Args({20, 1})
    ->Args({20, 2})
    ->Args({60, 1})
    ->Args({60, 2})
    ->Args({200, 0})
    ->Args({2000, 0})
    ->Unit(benchmark::kMillisecond);

// Times the first 10 modes of m about its reference state, with the counters of the result.
void time_ten_modes(benchmark::State& state, const rf::solver::Model& m) {
  const rf::solver::State about = rf::solver::make_state(m);
  rf::solver::ModalOptions o;
  o.n_modes = 10;
  rf::solver::ModalResult r;
  for (auto _ : state) {
    r = rf::solver::modal_analysis(m, about, o);
    benchmark::DoNotOptimize(r.modes.data());
  }
  state.counters["dofs"] = r.n_dof;
  state.counters["dense"] = r.dense;
  state.counters["damped"] = r.damped;
  state.counters["f1_Hz"] = r.modes[0].frequency;
  state.counters["zeta1"] = r.modes[0].damping_ratio;
}

// The GRM's first 10 modes about its reference state: 77 dofs (114 free, 37 joint rows), flexible joints (variant 0)
// or flexible damped joints (variant 1). Run from the repository root (the sample's path is relative).
void BM_GrmModes(benchmark::State& state) {
  const char* file =
      state.range(0) == 0 ? "samples/grm/grm_flexible_joints.yaml" : "samples/grm/grm_flexible_damped_joints.yaml";
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = rf::model::read_spec(file, sink);
  rf::solver::Model m;
  if (!sink.has_errors()) m = rf::model::compile_model(spec, sink);
  if (sink.has_errors()) {
    state.SkipWithError(sink.format_all().c_str());
    return;
  }
  time_ten_modes(state, m);
}
BENCHMARK(BM_GrmModes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The beam on a hinge about y at its start (stiffness 10 N m/rad, damping 0.01 N m s/rad): 10 damped modes.
void BM_DampedHingeBeamModes(benchmark::State& state) {
  time_ten_modes(state, slender_cantilever(static_cast<int>(state.range(0)),
                                           "joints: [{name: hinge, type: revolute, a: ground, b: rod.start, position: "
                                           "[0, 0, 0], axis: [0, 1, 0], stiffness: 10.0, damping: 0.01}]\n"));
}
BENCHMARK(BM_DampedHingeBeamModes)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
