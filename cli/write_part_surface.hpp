// cli/write_part_surface.hpp — `rodforge build`'s copy of each part's surface (the imported mesh in world
// metres), which the model file's `surfaces:` entries bind, so `rodforge solve` deforms the CAD mesh.
#pragma once
#include <filesystem>

#include "importer/assembly.hpp"

namespace rf::cli {

/// Writes `part`'s mesh in world coordinates (X_WP and scale applied) to `path` as binary little-endian PLY,
/// atomically, with vertices in the importer's order. Coordinates are single precision, as in every mesh the
/// exporter writes, so an unloaded run writes back exactly these positions. Throws exporter::OutputError.
void write_part_surface(const importer::Part& part, const std::filesystem::path& path);

}  // namespace rf::cli
