// exporter/tables_sink.hpp — the run's CSV tables: nodes.csv and elements.csv (the output contract, when
// WriterOptions::contract_tables) and stations.csv, points.csv and reactions.csv (when WriterOptions::tables).
#pragma once
#include <memory>
#include <vector>

#include "exporter/sink.hpp"

namespace rf::exporter {

class TablesSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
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
  std::vector<int> point_index_;  // into model.points
  int last_step_ = -1;
  double last_time_ = 0.0;
};

}  // namespace rf::exporter
