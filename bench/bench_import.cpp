// bench/bench_import.cpp — import speed: a 1-million-triangle binary STL loads, repairs and gets
// its mass properties in under 3 s (Release). The mesh (a UV sphere, 998 000 triangles, unwelded as STL
// stores it) is generated here, written once to the temp folder, and read through import_assembly.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "importer/import_assembly.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/read_assimp.hpp"
#include "importer/repair_mesh.hpp"

namespace {

namespace fs = std::filesystem;
using rf::importer::TriMesh;

const fs::path& big_stl() {
  static const fs::path file = [] {
    const fs::path f = fs::temp_directory_path() / ("rodforge_bench_sphere_" + std::to_string(::getpid()) + ".stl");
    const TriMesh m = rf::importer::make_sphere(0.1, 1000);
    std::ofstream out(f, std::ios::binary);
    std::string header(80, ' ');
    out.write(header.data(), 80);
    const uint32_t n = static_cast<uint32_t>(m.n_faces());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (int t = 0; t < m.n_faces(); ++t) {
      float rec[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(m.V(m.F(t, k), c));
      out.write(reinterpret_cast<const char*>(rec), sizeof rec);
      out.write("\0\0", 2);
    }
    return f;
  }();
  return file;
}

void BM_ImportStl1M(benchmark::State& state) {
  const std::string file = big_stl().string();
  rf::importer::ImportOptions opt;
  opt.unit = 1.0;
  int faces = 0, vertices = 0;
  for (auto _ : state) {
    rf::DiagnosticSink sink;
    const auto a = rf::importer::import_assembly(file, opt, sink);
    if (sink.has_errors() || a.parts.size() != 1 || !a.parts[0].mass) state.SkipWithError(sink.format_all().c_str());
    else {
      faces = a.parts[0].mesh.n_faces();
      vertices = a.parts[0].mesh.n_vertices();
      benchmark::DoNotOptimize(a.parts[0].mass->volume);
    }
  }
  state.counters["triangles"] = faces;
  state.counters["vertices"] = vertices;
}
// Read, repair and mass properties, as rodforge does: the binary STL is read in this process
// (importer/read_binary_stl.cpp).
BENCHMARK(BM_ImportStl1M)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// Reading the same file with assimp in a child process (importer/read_in_child), how every other format is
// read: what the direct reader saves (the child's CPU time is not in the CPU column).
void BM_ReadStl1MAssimpInChild(benchmark::State& state) {
  const std::string file = big_stl().string();
  rf::importer::ImportOptions opt;
  for (auto _ : state) {
    rf::DiagnosticSink sink;
    const auto a = rf::importer::read_assimp(file, opt, sink);
    if (sink.has_errors() || a.parts.size() != 1) state.SkipWithError(sink.format_all().c_str());
  }
}
BENCHMARK(BM_ReadStl1MAssimpInChild)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// The repair pass alone on the same soup (no file reading), to see where the time goes.
void BM_RepairSoup1M(benchmark::State& state) {
  const TriMesh m = rf::importer::make_sphere(0.1, 1000);
  TriMesh soup;
  soup.V.resize(3 * m.n_faces(), 3);
  soup.F.resize(m.n_faces(), 3);
  for (int f = 0; f < m.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      soup.V.row(3 * f + k) = m.V.row(m.F(f, k));
      soup.F(f, k) = 3 * f + k;
    }
  for (auto _ : state) {
    state.PauseTiming();
    TriMesh work = soup;
    state.ResumeTiming();
    benchmark::DoNotOptimize(rf::importer::repair_mesh(work));
  }
}
BENCHMARK(BM_RepairSoup1M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove(big_stl(), ec);
  return 0;
}
