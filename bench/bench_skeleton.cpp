// bench/bench_skeleton.cpp — skeleton centerline speed: a generated slender part of about 40k
// triangles (a half torus, tube radius 1/10 of the arc radius) at the default remeshing (1 % of the
// bounding-box diagonal) and at a remeshing fine enough that the flow itself runs on about 40k faces, and
// the real soft parts of ../shared/data/real (skipped when absent). Peak memory: run one benchmark per
// process under /usr/bin/time -v (docs/benchmarks.md, section Skeleton).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "importer/import_assembly.hpp"
#include "tests/topology/implicit_mesh.hpp"
#include "topology/centerline_polyline.hpp"
#include "topology/skeleton_centerline.hpp"

namespace {

using rf::importer::TriMesh;
using rf::topology::SkeletonOptions;

const TriMesh& half_torus() {
  static const TriMesh m = rf::topology::test::mesh_implicit(rf::topology::test::torus_segment(0.1, 0.01, M_PI),
                                                            rf::Vec3(-0.115, -0.015, -0.015),
                                                            rf::Vec3(0.115, 0.115, 0.015), 0.0021);
  return m;
}

void run(benchmark::State& state, const TriMesh& mesh, const SkeletonOptions& opt, const std::string& name) {
  size_t branches = 0, points = 0;
  double length = 0.0;
  for (auto _ : state) {
    rf::DiagnosticSink sink;
    const auto c = rf::topology::skeleton_centerline(mesh, opt, sink, name);
    if (sink.has_errors() || c.branches.empty()) {
      state.SkipWithError(sink.format_all().c_str());
      return;
    }
    branches = c.branches.size();
    points = 0;
    length = 0.0;
    for (const auto& b : c.branches) {
      points += b.points.size();
      length += rf::topology::polyline_length(b.points);
    }
  }
  state.counters["faces"] = mesh.n_faces();
  state.counters["branches"] = static_cast<double>(branches);
  state.counters["points"] = static_cast<double>(points);
  state.counters["length_mm"] = 1e3 * length;
}

/// Argument: remeshing edge length in 1e-4 of the bounding-box diagonal (100 = the default 1 %).
void BM_SkeletonHalfTorus40k(benchmark::State& state) {
  SkeletonOptions opt;
  opt.remesh_relative_edge = 1e-4 * static_cast<double>(state.range(0));
  run(state, half_torus(), opt, "half torus");
}
BENCHMARK(BM_SkeletonHalfTorus40k)->Arg(100)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(3);

struct RealPart {
  const char* name;
  const char* path;  // under ../shared/data/real
  double unit;
};
const RealPart kRealParts[] = {
    {"CableGripper finger", "SoftRobots/examples/tutorials/CableGripper/details/data/mesh/finger.stl", 1e-3},
    {"Trunk", "SoftRobots/examples/tutorials/Trunk/mesh/trunk.stl", 1e-3},
    {"Tentacle", "SoftRobots/examples/component/constraint/UnilateralPlaneConstraint/mesh/Tentacle.stl", 1e-3},
    {"PneuNet", "SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl", 1e-3},
    {"SoftFingerDesign finger", "SoftRobots/examples/tutorials/SoftFingerDesign/details/Data/finger.stl", 1.0},
    {"Tige", "Cosserat/examples/python3/actuators/mesh/Tige.STL", 1e-3},
    {"carotids", "BeamAdapter/examples/mesh/carotids.stl", 1e-3},
    {"softmatics finger", "softmatics/softmatics_description/meshes/visual/finger.stl", 1.0},
};

void BM_SkeletonRealPart(benchmark::State& state) {
  const RealPart& part = kRealParts[state.range(0)];
  const auto file = std::filesystem::path(RODFORGE_SOURCE_DIR) / ".." / "shared" / "data" / "real" / part.path;
  state.SetLabel(part.name);
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("real data not present");
    return;
  }
  rf::importer::ImportOptions io;
  io.unit = part.unit;
  rf::DiagnosticSink sink;
  const auto a = rf::importer::import_assembly(file.string(), io, sink);
  if (a.parts.size() != 1) {
    state.SkipWithError(sink.format_all().c_str());
    return;
  }
  run(state, a.parts[0].mesh, {}, part.name);
}
BENCHMARK(BM_SkeletonRealPart)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
