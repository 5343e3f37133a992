// exporter/animation_sink.hpp — animation.glb: the placed skin of every stored frame as one morph-target
// animated GLB (gltf_writer.hpp), assembled at finish.
#pragma once
#include <memory>

#include "exporter/gltf_writer.hpp"
#include "exporter/sink.hpp"

namespace rf::exporter {

class AnimationSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
  void on_frame(const Frame& frame) override;
  /// Statics play load factor 0 to 1 in WriterOptions::animation_seconds, dynamics in real time.
  void finish(const RunSummary& run) override;

 private:
  const SinkContext* run_ = nullptr;
  std::unique_ptr<GltfAnimationWriter> animation_;  // null without surfaces
};

}  // namespace rf::exporter
