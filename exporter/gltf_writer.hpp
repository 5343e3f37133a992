// exporter/gltf_writer.hpp — glTF 2.0 output: deformed meshes of one frame (.gltf with an embedded buffer,
// or .glb), and the animated GLB of a whole run.
//
// Written by hand with nlohmann-json rather than through assimp: assimp 5.2's glTF exporter cannot write
// morph-target animations, and exporting to memory names the external buffer "$blobfile.bin". What we
// write is small and checked by the Khronos glTF validator in tests/exporter.
//
// The animation uses morph targets: one node and mesh per part, the reference vertices as base positions,
// one target per stored frame (its displacement from the reference) and a LINEAR weights animation that
// is one-hot at each frame's time, so vertices move exactly through every frame's skinned positions.
// Frames are appended as they arrive to a temporary file laid out as the GLB itself: header, a JSON chunk
// reserved for up to `max_frames` frames, then the BIN chunk whose first bytes are the frames' morph
// targets. finish() writes the JSON into the reserved space, appends the rest of the buffer and renames the
// file into place, so the targets are written once. Only when more frames arrived than were reserved (or
// the JSON outgrows its room) are the kept frames copied into a fresh GLB.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/types.hpp"

namespace rf::exporter {

/// A mesh to write: name, triangles and positions (not owned).
struct GltfMesh {
  std::string name;
  const std::vector<std::array<std::uint32_t, 3>>* F = nullptr;
  const std::vector<Eigen::Vector3f>* V = nullptr;
};

/// Writes one frame's meshes: binary GLB, or .gltf JSON with its buffer embedded as a data URI.
/// Atomic; throws OutputError.
void write_gltf_meshes(const std::filesystem::path& path, const std::vector<GltfMesh>& meshes, bool binary);

/// Records frames of a run and assembles the animated GLB at finish().
class GltfAnimationWriter {
 public:
  /// `reference` holds every part's reference vertices (the morph base), `F` its triangles.
  /// `max_frames` (> 1) sizes the reserved JSON chunk; use the finish() value.
  GltfAnimationWriter(std::filesystem::path path, std::vector<std::string> names,
                      std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F,
                      std::vector<std::vector<Eigen::Vector3f>> reference, int max_frames = 250);
  ~GltfAnimationWriter();  // removes the temporary frame file
  GltfAnimationWriter(const GltfAnimationWriter&) = delete;
  GltfAnimationWriter& operator=(const GltfAnimationWriter&) = delete;

  /// Appends one frame (positions of every part, same order and sizes as the reference).
  void add_frame(double time, const std::vector<std::vector<Eigen::Vector3f>>& positions);
  /// Writes the GLB with at most `max_frames` frames (evenly chosen, first and last kept), frame times
  /// scaled by `time_scale` [s per unit of frame time]. Throws OutputError.
  void finish(int max_frames, double time_scale);
  std::size_t frame_count() const { return times_.size(); }

 private:
  std::filesystem::path path_, tmp_;
  std::vector<std::string> names_;
  std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F_;
  std::vector<std::vector<Eigen::Vector3f>> ref_;
  std::fstream frames_;
  std::vector<double> times_;
  std::vector<std::array<float, 6>> minmax_;  // (frames x parts) displacement bounds
  std::vector<float> scratch_;
  int reserved_frames_ = 0;            // frames the JSON reservation is sized for
  std::uint64_t json_reserved_ = 0;    // bytes reserved for the JSON chunk's content (multiple of 4)
  std::uint64_t frames_base_ = 0;      // file offset of the first frame = start of the BIN chunk's data
};

}  // namespace rf::exporter
