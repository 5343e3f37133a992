// exporter/meshes_sink.hpp — the placed skin as mesh files, meshes/FORMAT/frame_NNNNNN.EXT for every
// format of WriterOptions::mesh_formats: every stored frame, or the last one (meshes_last_frame_only).
#pragma once
#include "exporter/sink.hpp"

namespace rf::exporter {

class MeshesSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
  void on_frame(const Frame& frame) override;
  void finish(const RunSummary& run) override;

 private:
  void write_meshes(int step);

  const SinkContext* run_ = nullptr;
  bool have_frame_ = false;
  int last_step_ = 0;
};

}  // namespace rf::exporter
