// cli/bind_surfaces.hpp — the model file's `surfaces:` read through the importer and bound to the compiled
// model: the skin `rodforge solve` deforms and stores with its results.
#pragma once
#include <memory>

#include "common/diagnostics.hpp"
#include "exporter/result_writer.hpp"
#include "solver/model.hpp"
#include "model/spec.hpp"

namespace rf::cli {

/// A surface mesh as read for skinning: every part of the file in world coordinates, vertices at bit-identical
/// positions merged (an STL's triangle soup becomes a connected surface), in the order of their first
/// appearance, so output vertex k is the k-th distinct position of the input; triangles that collapse are
/// dropped. No other repair: what is written back maps to what was read.
struct SurfaceMesh {
  std::vector<Vec3> V;
  std::vector<std::array<std::uint32_t, 3>> F;
};
/// Reads `path` (any format the importer reads, in metres); problems go to `sink` at `at` with `label`.
bool read_surface_mesh(const std::string& path, const SourceLoc& at, const std::string& label, SurfaceMesh& out,
                       DiagnosticSink& sink);

/// The skin of a model with `surfaces:`: each beam's soft part bound to it (instead of its generated surface;
/// a branched part to all its beams, in the place of the first),
/// the generated surface (options' segments, rings, sections) for every other beam, every rigid part bound
/// to its body, then the ground's parts (static). Null when the spec has no surfaces (the writer then generates every beam's surface). A mesh
/// that cannot be read is an error in `sink` naming the surface and file.
std::shared_ptr<const exporter::Skin> bind_surfaces(const model::Spec& spec, const solver::Model& model,
                                                    const exporter::WriterOptions& options, DiagnosticSink& sink);

}  // namespace rf::cli
