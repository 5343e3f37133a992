// exporter/animation_sink.cpp — the animated GLB of a run.
#include "exporter/animation_sink.hpp"

namespace rf::exporter {

void AnimationSink::begin(const SinkContext& run) {
  run_ = &run;
  if (!run.surfaces || run.surfaces->skin->parts.empty()) return;
  std::vector<std::string> names;
  std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F;
  std::vector<std::vector<Eigen::Vector3f>> ref;
  for (const auto& part : run.surfaces->skin->parts) {
    names.push_back(part.name);
    F.push_back(&part.F);
    std::vector<Eigen::Vector3f> r(part.X_ref.size());
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = part.X_ref[i].cast<float>();
    ref.push_back(std::move(r));
  }
  animation_ = std::make_unique<GltfAnimationWriter>(run.out / "animation.glb", names, F, std::move(ref),
                                                     run.options.animation_max_frames);
}

void AnimationSink::on_frame(const Frame& frame) {
  if (animation_) animation_->add_frame(frame.data.time, run_->surfaces->positions);
}

void AnimationSink::finish(const RunSummary& run) {
  const WriterOptions& o = run_->options;
  if (animation_ && animation_->frame_count() > 0)
    animation_->finish(o.animation_max_frames, is_statics(run) ? o.animation_seconds : 1.0);
  animation_.reset();
}

}  // namespace rf::exporter
