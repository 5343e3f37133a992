// bench/bench_statics.cpp — speed of the static solver on every benchmark sample and of its parts
// (one element, one assembly, one factorisation). Run from the repository root, Release build:
//   build/bench/bench_statics --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>

#include "solver/assembly.hpp"
#include "solver/beam_element.hpp"
#include "solver/lie/se3.hpp"
#include "solver/sparse_lu.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"

namespace {

std::filesystem::path samples_dir() {
  if (const char* d = std::getenv("RODFORGE_SAMPLES")) return d;
  return std::filesystem::path(RODFORGE_SOURCE_DIR) / "samples" / "benchmarks";
}

struct Loaded {
  rf::solver::Model model;
  rf::solver::StaticOptions options;
};

Loaded load(const std::filesystem::path& file, int elements_override = 0) {
  rf::DiagnosticSink sink;
  rf::model::Spec spec = rf::model::read_spec(file.string(), sink);
  if (elements_override > 0)
    for (auto& b : spec.beams) b.elements = elements_override;
  Loaded l;
  if (!sink.has_errors()) l.model = rf::model::compile_model(spec, sink);
  if (sink.has_errors()) throw std::runtime_error(sink.format_all());
  l.options = rf::model::static_options(spec.analysis.statics);
  return l;
}

void BM_Solve(benchmark::State& state, std::filesystem::path file, int elements) {
  const Loaded l = load(file, elements);
  rf::solver::StaticResult r;
  for (auto _ : state) {
    r = rf::solver::solve_static(l.model, l.options);
    benchmark::DoNotOptimize(r.X_WN.data());
  }
  if (!r.converged) state.SkipWithError(r.message.c_str());
  state.counters["elements"] = l.model.n_elements;
  state.counters["increments"] = r.steps;
  state.counters["rejected"] = r.rejected_steps;
  state.counters["iterations"] = r.newton_iterations;
  // Seconds per Newton iteration (printed with an SI prefix, e.g. 41u = 41 us).
  state.counters["s_per_newton_it"] =
      benchmark::Counter(r.newton_iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Element(benchmark::State& state) {
  rf::Vec6 d;
  d << 0.05, 0.001, -0.002, 0.01, 0.07, -0.03;
  const rf::SE3 A = rf::lie::exp_se3((rf::Vec6() << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished());
  const rf::SE3 B = A * rf::lie::exp_se3(d);
  rf::Vec6 e0;
  e0 << 1, 0, 0, 0, 0, 0;
  const rf::Mat6 C = rf::Vec6(1e6, 1e6, 1e6, 1, 1, 1).asDiagonal().toDenseMatrix();
  rf::solver::BeamElementOutput out;
  for (auto _ : state) {
    rf::solver::compute_beam_element(A, B, 0.05, e0, C, true, out);
    benchmark::DoNotOptimize(out.K.data());
  }
}
BENCHMARK(BM_Element);

void BM_AssembleAndFactor(benchmark::State& state) {
  const Loaded l = load(samples_dir() / "cantilever_tip_load.yaml", static_cast<int>(state.range(0)));
  rf::solver::Workspace ws = rf::solver::make_workspace(l.model);
  rf::solver::SparseLU lu;
  lu.analyze(ws.K);
  const bool factor = state.range(1) != 0;
  for (auto _ : state) {
    rf::solver::compute_internal_forces(l.model, l.model.node_X0, true, ws);
    rf::solver::compute_external_forces(l.model, l.model.node_X0, 1.0, true, ws);
    if (factor) lu.factorize(ws.K);
    benchmark::DoNotOptimize(ws.g.data());
  }
}
BENCHMARK(BM_AssembleAndFactor)->Args({20, 0})->Args({20, 1})->Args({200, 0})->Args({200, 1});

// One Newton iteration's factorisation and solve of the 20-element cantilever's tangent, by each path
// (range(1): 0 automatic, 1 KLU, 2 band). range(0) = m > 0 couples the first free node to free node m with
// dense 6x6 blocks on both sides, which widens the band to 6 m - 1 on each side while adding only 72 entries:
// the sweep over m places the band fill (the `band_fill` counter) at which KLU catches up; m = 20 closes a ring.
void BM_Factorize(benchmark::State& state) {
  const Loaded l = load(samples_dir() / "cantilever_tip_load.yaml", 20);
  rf::solver::Workspace ws = rf::solver::make_workspace(l.model);
  rf::solver::compute_internal_forces(l.model, l.model.node_X0, true, ws);
  Eigen::SparseMatrix<double> K = ws.K;
  if (const int m = static_cast<int>(state.range(0)); m > 0) {
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < K.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it) t.emplace_back(it.row(), j, it.value());
    const double c = 1e-3 * K.coeff(0, 0);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) t.emplace_back(i, 6 * m - 6 + j, c), t.emplace_back(6 * m - 6 + j, i, c);
    K.setFromTriplets(t.begin(), t.end());
    K.makeCompressed();
  }
  const auto method = static_cast<rf::solver::SparseLU::Method>(state.range(1));
  rf::solver::SparseLU lu(method);
  lu.analyze(K);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(K.rows()), x = b;
  for (auto _ : state) {
    lu.factorize(K);
    x = b;
    lu.solve_in_place(x);
    benchmark::DoNotOptimize(x.data());
  }
  int kl = 0, ku = 0;
  for (int j = 0; j < K.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it)
      kl = std::max(kl, static_cast<int>(it.row()) - j), ku = std::max(ku, j - static_cast<int>(it.row()));
  state.counters["band_fill"] = static_cast<double>(K.nonZeros()) / (static_cast<double>(K.rows()) * (kl + ku + 1));
  state.counters["banded"] = lu.banded();
}
BENCHMARK(BM_Factorize)->ArgsProduct({{0, 3, 4, 5, 6, 8, 12, 20}, {1, 2}})->Args({0, 0});

}  // namespace

int main(int argc, char** argv) {
  for (const auto& entry : std::filesystem::directory_iterator(samples_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    benchmark::RegisterBenchmark(("Solve/" + name).c_str(), BM_Solve, entry.path(), 0)->Unit(benchmark::kMillisecond);
    if (name == "cantilever_tip_load")
      benchmark::RegisterBenchmark(("Solve/" + name + "_200el").c_str(), BM_Solve, entry.path(), 200)
          ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
