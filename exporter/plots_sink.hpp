// exporter/plots_sink.hpp — plots/*.svg of a run (and their PNG copies with WriterOptions::png_plots): a still
// of the deformed geometry at the last stored frame, the displacement of every output point against the load
// factor or time, and along every beam at the last frame: the section forces and moments (said to be zero
// where they are within round-off of the stresses at play, as in a beam curled by its actuation alone), the
// twist and curvatures, and an actuated beam's active stress.
#pragma once
#include <string>
#include <vector>

#include "exporter/sink.hpp"

namespace rf::exporter {

/// One written plot: its file in plots/, the SVG drawing and the PNG copy's file ("" without one).
struct PlotFigure {
  std::string file, svg, png_file;
};

class PlotsSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
  void on_frame(const Frame& frame) override;
  /// Writes nothing when no frame was stored.
  void finish(const RunSummary& run) override;
  /// The plots written by finish(), in order.
  const std::vector<PlotFigure>& figures() const { return figures_; }

 private:
  void add_figure(const std::string& file, std::string svg);
  std::string deformed_still() const;
  void add_displacement_plots(const std::string& x_label);
  void add_section_plots();

  const SinkContext* run_ = nullptr;
  std::vector<int> point_index_;          // into model.points
  std::vector<double> times_;             // (frames)
  std::vector<std::vector<Vec3>> point_u_;  // (frames) x (points) displacement
  std::vector<SE3> last_X_;
  std::vector<Vec6> last_stress_;         // of the last frame that had element data
  std::vector<Vec6> last_strain_;         // eps - eps0 of that frame
  int last_step_ = 0;
  double last_time_ = 0.0;
  bool statics_ = true;
  std::vector<PlotFigure> figures_;
};

}  // namespace rf::exporter
