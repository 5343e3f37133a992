// exporter/report_sink.hpp — report.html: the run summary, the output points at the last frame, the plots of
// a PlotsSink inline (no scripts, no network: the page opens from disk) and links to the other outputs; a modal run's
// frequency table and pictures of its first modes.
#pragma once
#include <vector>

#include "exporter/plots_sink.hpp"
#include "exporter/sink.hpp"

namespace rf::exporter {

/// The outputs report.html links to besides summary.json and tables/.
struct ReportLinks {
  bool paraview = false;   // beams.pvd and surfaces.pvd
  bool animation = false;  // animation.glb
};

class ReportSink : public Sink {
 public:
  /// `plots` (may be null: no figures) must be finished before this sink.
  ReportSink(const PlotsSink* plots, ReportLinks links) : plots_(plots), links_(links) {}
  void begin(const SinkContext& run) override;
  void on_frame(const Frame& frame) override;
  /// Writes nothing when no frame was stored.
  void finish(const RunSummary& run) override;

 private:
  void write_summary_table(std::ostream& h, const RunSummary& run) const;
  void write_points_table(std::ostream& h) const;
  void write_modes_section(std::ostream& h, const RunSummary& run) const;

  const PlotsSink* plots_;
  ReportLinks links_;
  const SinkContext* run_ = nullptr;
  std::vector<int> point_index_;  // into model.points
  std::vector<SE3> last_X_;
  bool have_frame_ = false;
};

}  // namespace rf::exporter
