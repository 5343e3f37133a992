// bench/bench_export.cpp — exporting 100 frames of a 200k-vertex skinned part to the ParaView series (.vtu)
// and the animated GLB (target: under 5 s in Release). Two skins of ~200k vertices around one
// 100-element beam: the generated tube (rings share their station, one exp per ring) and a "CAD" mesh
// bound by projection (every vertex its own station, one exp per vertex). Frames bend the beam into
// arcs of growing curvature (exact helicoidal poses).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "exporter/result_writer.hpp"
#include "solver/lie/se3.hpp"
#include "model/compile_model.hpp"

namespace {
using namespace rf;
namespace fs = std::filesystem;

constexpr char kBeam[] = R"(beams:
  - name: finger
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 100
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}
supports:
  - {point: finger.start, type: clamp}
)";

const solver::Model& model() {
  static const solver::Model m = [] {
    DiagnosticSink sink;
    return model::compile_model(model::read_spec_from_string(kBeam, "bench.yaml", sink), sink);
  }();
  return m;
}

// Frame k: the beam bent into an arc of curvature kappa_k about y (node poses exp(s [1,0,0,0,kappa,0])).
std::vector<SE3> frame_poses(const solver::Model& m, int k, int n_frames) {
  const double kappa = -2.0 * M_PI * k / (n_frames - 1);
  std::vector<SE3> X(m.n_nodes);
  for (int n = 0; n < m.n_nodes; ++n) {
    Vec6 xi;
    xi << m.node_X0[n].p.x(), 0, 0, 0, kappa * m.node_X0[n].p.x(), 0;
    X[n] = lie::exp_se3(xi);
  }
  return X;
}

// Bytes this process has passed to write() so far (/proc/self/io "wchar"): with the final files' size
// it shows whether anything was written twice (the GLB's morph targets, for one, are written once).
double bytes_written_so_far() {
  std::ifstream io("/proc/self/io");
  std::string key;
  double value = 0.0;
  while (io >> key >> value)
    if (key == "wchar:") return value;
  return 0.0;
}

void run_export(benchmark::State& state, bool cad) {
  const solver::Model& m = model();
  const int n_frames = 100;
  auto skin = std::make_shared<exporter::Skin>();
  exporter::SkinPart tube = exporter::beam_surface(m, 0, {exporter::BeamSection::Kind::Circle, 0.03, 0, 0, 0}, 200, 10);
  if (cad) {  // same surface, every vertex moved off its ring: bound by projection, one station each
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-4e-4, 4e-4);
    std::vector<Vec3> V = tube.X_ref;
    for (auto& v : V) v.x() = std::clamp(v.x() + jitter(rng), 0.0, 1.0);
    skin->parts.push_back(exporter::bind_beam_part(m, 0, "finger_cad", V, tube.F));
  } else {
    skin->parts.push_back(std::move(tube));
  }
  state.counters["vertices"] = static_cast<double>(skin->vertex_count());
  std::vector<std::vector<SE3>> frames;
  for (int k = 0; k < n_frames; ++k) frames.push_back(frame_poses(m, k, n_frames));
  const fs::path out = fs::temp_directory_path() / ("rodforge_bench_export_" + std::to_string(::getpid()));
  const double wchar_before = bytes_written_so_far();
  for (auto _ : state) {
    exporter::WriterOptions o;
    o.skin = skin;
    o.report = false;
    o.tables = false;
    o.save_skin = false;
    exporter::ResultWriter w(m, out, o);
    for (int k = 0; k < n_frames; ++k) {
      exporter::FrameData f;
      f.step = k;
      f.time = static_cast<double>(k) / (n_frames - 1);
      f.X_WN = &frames[k];
      w.write_frame(f, k == n_frames - 1);
    }
    exporter::RunSummary run;
    run.status = "converged";
    run.analysis = "static";
    run.X_WN = frames.back();
    w.finish(run);
  }
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) bytes += e.file_size();
  state.counters["MB_written"] = static_cast<double>(bytes) / 1e6;  // size of the files
  state.counters["MB_write_calls"] = (bytes_written_so_far() - wchar_before) / 1e6;  // bytes passed to write()
  fs::remove_all(out);
}

void BM_Export100FramesTube200k(benchmark::State& s) { run_export(s, false); }
void BM_Export100FramesCad200k(benchmark::State& s) { run_export(s, true); }
BENCHMARK(BM_Export100FramesTube200k)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Export100FramesCad200k)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
