// exporter/result_writer.hpp — everything a run writes to its output folder, fed one frame at a time
// (a converged load increment or an output time), so long runs stream to disk. ResultWriter is the
// dispatcher: it owns the sinks of the output families chosen for the run (sink.hpp), places the skin once
// per frame for them, feeds them in a fixed order and writes summary.json last. Formats are added as sinks
// here, not in the CLI.
#pragma once
#include <filesystem>
#include <memory>
#include <vector>

#include "exporter/sink.hpp"

namespace rf::exporter {

/// The output families of a run, in the order their sinks are fed.
enum class OutputFamily {
  tables,     // tables/*.csv (TablesSink)
  vtk,        // ParaView series (VtkSink)
  animation,  // animation.glb (AnimationSink)
  meshes,     // meshes/FORMAT/* (MeshesSink)
  plots,      // plots/*.svg, *.png (PlotsSink)
  report,     // report.html (ReportSink; its figures come from the plots)
};

/// The families the switches of `options` select: tables (contract_tables or tables), vtk, animation,
/// meshes (a mesh format given), plots and report (report).
std::vector<OutputFamily> output_families(const WriterOptions& options);

class ResultWriter {
 public:
  /// Writes the families output_families(options) selects.
  ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir, const WriterOptions& options);
  /// Writes `families` (any order; each fed in OutputFamily order). Creates OUT and OUT/tables (throws
  /// OutputError naming the folder when it cannot), binds the skin when a family draws surfaces (saved as
  /// geometry/skin.rfskin with options.save_skin; a given CAD skin is saved with the tables alone too, for a
  /// later `rodforge export`) and begins every sink. Throws std::invalid_argument for an
  /// unknown mesh format.
  ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir, const WriterOptions& options,
               const std::vector<OutputFamily>& families);
  ~ResultWriter();
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  /// Adds a sink fed after the others (begun at once).
  void add_sink(std::unique_ptr<Sink> sink);
  /// Stores one frame. `last` marks the final frame (always stored).
  void write_frame(const FrameData& frame, bool last = false);
  /// Finishes every sink in order, then writes summary.json; call once, converged or not.
  void finish(const RunSummary& run);
  /// The skin in use (empty when no family draws surfaces or options.surfaces is false).
  const Skin& skin() const;
  const WriterOptions& options() const { return options_; }

 private:
  const solver::Model& model_;
  WriterOptions options_;
  PlacedSkin surfaces_;
  SinkContext context_;
  ElementFrames element_frames_;  // of the frame being fed
  std::vector<std::unique_ptr<Sink>> sinks_;
};

}  // namespace rf::exporter
