// exporter/tables_sink.hpp — the run's CSV tables: nodes.csv and elements.csv (the output contract, when
// WriterOptions::contract_tables), with energy.csv (dynamics), joints.csv (a model with joints) and controllers.csv
// (dynamics with controllers) written for every step, stored or not; and stations.csv, points.csv and reactions.csv
// (when WriterOptions::tables).
#pragma once
#include <memory>
#include <vector>

#include "exporter/sink.hpp"
#include "exporter/write_controllers.hpp"
#include "exporter/write_energy.hpp"
#include "exporter/write_joints.hpp"

namespace rf::exporter {

class TablesSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
  void on_step(const FrameData& step) override;
  void on_frame(const Frame& frame) override;
  void finish(const RunSummary& run) override;

 private:
  void write_stations(const Frame& frame);
  void write_points(const Frame& frame);
  void write_reactions(const RunSummary& run);

  const SinkContext* run_ = nullptr;
  std::unique_ptr<NodeTableWriter> nodes_;
  std::unique_ptr<ElementTableWriter> elements_;
  std::unique_ptr<AtomicFile> stations_, points_;
  std::unique_ptr<EnergyTableWriter> energy_;
  std::unique_ptr<JointTableWriter> joints_;
  std::unique_ptr<ControllerTableWriter> controllers_;
  std::vector<int> point_index_;  // into model.points
  int last_step_ = -1;
  double last_time_ = 0.0;
};

}  // namespace rf::exporter
