// exporter/meshes_sink.cpp — deformed meshes of a run's frames.
#include "exporter/meshes_sink.hpp"

#include "exporter/mesh_writer.hpp"

namespace rf::exporter {

void MeshesSink::begin(const SinkContext& run) {
  run_ = &run;
  for (const auto& f : run.options.mesh_formats) ensure_directory(run.out / "meshes" / f);
}

void MeshesSink::write_meshes(int step) {
  const PlacedSkin& s = *run_->surfaces;
  std::vector<GltfMesh> meshes;
  for (std::size_t p = 0; p < s.skin->parts.size(); ++p)
    meshes.push_back({s.skin->parts[p].name, &s.skin->parts[p].F, &s.positions[p]});
  for (const auto& fmt : run_->options.mesh_formats)
    write_mesh_file(run_->out / "meshes" / fmt / frame_file_name("frame_", step, mesh_extension(fmt)), fmt, meshes);
}

void MeshesSink::on_frame(const Frame& frame) {
  have_frame_ = true;
  last_step_ = frame.data.step;
  if (run_->surfaces && !run_->options.meshes_last_frame_only) write_meshes(frame.data.step);
}

void MeshesSink::finish(const RunSummary&) {
  if (run_->surfaces && run_->options.meshes_last_frame_only && have_frame_) write_meshes(last_step_);
}

}  // namespace rf::exporter
