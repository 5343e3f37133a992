// bench/bench_topology.cpp — speed of section extraction: a 200k-triangle slender part through the fast path,
// 50 sections and 50 torsion solves in under 2 s (Release). The part is a finely tessellated tapered tube
// (500 segments around, 100 along: 202 000 triangles), generated and repaired once outside the timing.
#include <benchmark/benchmark.h>

#include "importer/repair_mesh.hpp"
#include "topology/extract_beam.hpp"
#include "topology/swept_mesh.hpp"

namespace {

using namespace rf;

const importer::Part& tapered_tube() {
  static const importer::Part part = [] {
    importer::Part p;
    p.name = "tapered_tube";
    p.mesh = topology::make_swept_tube(topology::straight_path(Vec3::Zero(), Vec3(0.3, 0.05, 0.02)),
                                       [](double t) { return 0.02 - 0.01 * t; },
                                       [](double t) { return 0.015 - 0.008 * t; }, 500, 100);
    p.repair = importer::repair_mesh(p.mesh);
    return p;
  }();
  return part;
}

void BM_ExtractBeam200kTriangles50Stations(benchmark::State& state) {
  const importer::Part& part = tapered_tube();
  topology::BeamExtractionOptions o;
  o.n_stations = 50;
  o.material = {1.0e6, 0.45, 1100.0};
  for (auto _ : state) {
    DiagnosticSink sink;
    auto beam = topology::extract_beam(part, o, sink);
    if (!beam || sink.has_errors()) state.SkipWithError("extraction failed");
    benchmark::DoNotOptimize(beam);
  }
  state.counters["triangles"] = part.mesh.n_faces();
}
BENCHMARK(BM_ExtractBeam200kTriangles50Stations)->Unit(benchmark::kMillisecond);

// The torsion solve alone on one of that part's sections (two 500-gons).
void BM_TorsionSolveTubeSection(benchmark::State& state) {
  const topology::SectionShape s{{topology::SectionRegion{topology::circle_polygon(0.02, 500),
                                                          {topology::circle_polygon(0.015, 500, true)}}}};
  int n_triangles = 0;
  for (auto _ : state) benchmark::DoNotOptimize(topology::compute_torsion_constant(s, {}, &n_triangles));
  state.counters["triangles"] = n_triangles;
}
BENCHMARK(BM_TorsionSolveTubeSection)->Unit(benchmark::kMillisecond);

// Every property of that section: moments, the torsion solve and the four flexure solves for the shear
// coefficients on the same factorisation (what extract_beam does at each station).
void BM_SectionPropertiesTubeSection(benchmark::State& state) {
  const topology::SectionShape s{{topology::SectionRegion{topology::circle_polygon(0.02, 500),
                                                          {topology::circle_polygon(0.015, 500, true)}}}};
  for (auto _ : state) benchmark::DoNotOptimize(topology::compute_section_properties(s));
}
BENCHMARK(BM_SectionPropertiesTubeSection)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
