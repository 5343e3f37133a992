// model/run_size.cpp — a run's memory, frames and output size from its Spec (model/run_size.hpp).
#include "model/run_size.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <string>

#include "common/format_number.hpp"

namespace rf::model {
namespace {

// Measured on the tip-load cantilever with 1,000 and 10,000 elements (docs/limits.md): peak resident memory
// grows by about 26 kB per element (Newton matrices, the skin's tube surface, the output buffers); every stored
// frame writes about 3.8 kB per element (VTK, GLB animation, tables), and the run writes about 7 kB per element
// once (the reference geometry). Surfaces: their mesh files, read once and written twice per frame (VTK, GLB).
constexpr double kBaseMemory = 40e6;
constexpr double kMemoryPerElement = 30e3;
constexpr double kMemoryPerSurfaceByte = 6.0;
constexpr double kFrameBytesPerElement = 3.8e3;
constexpr double kOnceBytesPerElement = 7e3;
constexpr double kFrameBytesPerSurfaceByte = 2.0;
// Table rows per stored frame, measured on samples/controllers/pendulum_pid.yaml (one body, joint, point and
// controller, 2001 frames, 2.26 MB): energy and reactions 110 bytes, a rigid body's nodes.csv row 245, a joint's
// joints.csv row 285, a point's points.csv row with its plot in plots/ and report.html 350, a controller's
// controllers.csv row 145. A beam's nodes and points are in its per-element figure.
constexpr double kFrameBytes = 110.0;
constexpr double kFrameBytesPerBody = 245.0;
constexpr double kFrameBytesPerJoint = 285.0;
constexpr double kFrameBytesPerPoint = 350.0;
constexpr double kFrameBytesPerController = 145.0;

std::string count_text(std::int64_t n) {  // 130000 -> "130,000"
  std::string s = std::to_string(n);
  for (int k = static_cast<int>(s.size()) - 3; k > 0; k -= 3) s.insert(static_cast<size_t>(k), ",");
  return s;
}

}  // namespace

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  for (; bytes >= 1000.0 && u < 5; ++u) bytes /= 1000.0;
  return format_significant(bytes, bytes >= 100 ? 3 : 2) + " " + units[u];
}

RunSizeEstimate estimate_run_size(const Spec& spec) {
  RunSizeEstimate e;
  for (const BeamSpec& b : spec.beams) {
    const std::int64_t n = b.stations.empty() ? b.elements : static_cast<std::int64_t>(b.stations.size()) - 1;
    e.elements += std::max<std::int64_t>(n, 0);
    e.nodes += std::max<std::int64_t>(n, 0) + 1;
  }
  e.nodes += static_cast<std::int64_t>(spec.bodies.size());
  for (const SurfaceSpec& s : spec.surfaces) {
    std::filesystem::path file(s.mesh);
    if (file.is_relative() && !spec.file.empty()) file = std::filesystem::path(spec.file).parent_path() / file;
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec) e.surface_bytes += static_cast<double>(size);
  }
  const AnalysisSpec& a = spec.analysis;
  if (a.type == "dynamic") {
    const DynamicAnalysisSpec& d = a.dynamics;
    const double every = std::max(d.output_interval, d.step);
    const double frames = every > 0.0 ? std::floor(d.duration / every) + 1.0 : 1.0;
    e.stored_frames = frames < 9e18 ? static_cast<std::int64_t>(frames) : INT64_MAX;
  } else {
    e.stored_frames = spec.outputs.all_steps ? a.statics.load_steps + 1 : 2;  // increments adapt: at least these
  }
  const double elements = static_cast<double>(e.elements);
  // Without outputs.points every named point is reported; a body's counts here, a beam's are in its element figure.
  const double points = spec.outputs.points.empty() ? static_cast<double>(spec.bodies.size())
                                                    : static_cast<double>(spec.outputs.points.size());
  const double table_rows = kFrameBytes + kFrameBytesPerBody * static_cast<double>(spec.bodies.size()) +
                            kFrameBytesPerJoint * static_cast<double>(spec.joints.size()) +
                            kFrameBytesPerPoint * points +
                            kFrameBytesPerController * static_cast<double>(spec.controllers.size());
  e.memory_bytes = kBaseMemory + kMemoryPerElement * elements + kMemoryPerSurfaceByte * e.surface_bytes;
  e.output_bytes = kOnceBytesPerElement * elements +
                   static_cast<double>(e.stored_frames) *
                       (kFrameBytesPerElement * elements + kFrameBytesPerSurfaceByte * e.surface_bytes + table_rows);
  return e;
}

void check_run_size(const Spec& spec, const RunSizeEstimate& e, const RunSizeLimits& limits, DiagnosticSink& sink) {
  const std::string anyway = "; --allow-large runs it anyway";
  if (limits.memory_bytes > 0.0 && e.memory_bytes > limits.memory_bytes) {
    SourceLoc at{spec.file};
    for (const BeamSpec& b : spec.beams)  // the largest beam is where to act
      if (!b.elements_src.file.empty()) at = b.elements_src;
    sink.error(at, "the model has " + count_text(e.elements) + " beam elements, which would need about " +
                       format_bytes(e.memory_bytes) + " of memory, more than the " + format_bytes(limits.memory_bytes) +
                       " a run may take here: use fewer elements" + anyway);
  }
  const SourceLoc analysis_at = spec.analysis.src.file.empty() ? SourceLoc{spec.file} : spec.analysis.src;
  if (e.stored_frames > limits.max_frames) {
    const bool dynamic = spec.analysis.type == "dynamic";
    sink.error(analysis_at,
               "the analysis stores " + count_text(e.stored_frames) + " frames (about " + format_bytes(e.output_bytes) +
                   " of output); more than " + count_text(limits.max_frames) + " is taken for a mistake: " +
                   (dynamic ? "raise output_interval or shorten the duration" : "use fewer load_steps") + anyway);
  } else if (limits.disk_bytes > 0.0 && e.output_bytes > limits.disk_bytes) {
    sink.error(analysis_at, "the run would write about " + format_bytes(e.output_bytes) + " in " +
                                count_text(e.stored_frames) + " frames; the output folder's disk has " +
                                format_bytes(limits.disk_bytes) + " free" + anyway);
  }
}

}  // namespace rf::model
