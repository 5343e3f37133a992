// cli/write_part_surface.hpp — `rodforge build`'s copy of each part's surface (the imported mesh in world
// metres) and the model file's `surfaces:` entries that bind them, so `rodforge solve` deforms the CAD mesh.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "importer/assembly.hpp"

namespace rf::cli {

/// One surface of the model file `rodforge build` writes.
struct BuiltSurface {
  std::string name;   // the part's name (kept in the deformed meshes)
  std::string mesh;   // path relative to the model file
  std::string beam;   // the beam extracted from it
  std::vector<std::string> branches;  // a branched part: all its beams (`beams:`), else empty
};

/// Writes `part`'s mesh in world coordinates (X_WP and scale applied) to `path` as binary little-endian PLY,
/// atomically, with vertices in the importer's order. Coordinates are single precision, as in every mesh the
/// exporter writes, so an unloaded run writes back exactly these positions. Throws exporter::OutputError.
void write_part_surface(const importer::Part& part, const std::filesystem::path& path);

/// The `surfaces:` section for `surfaces` (empty string when there are none).
std::string surfaces_yaml(const std::vector<BuiltSurface>& surfaces);

}  // namespace rf::cli
