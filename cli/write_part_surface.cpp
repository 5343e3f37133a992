// cli/write_part_surface.cpp — a part's surface as PLY next to the model file, and its `surfaces:` entry.
#include "cli/write_part_surface.hpp"

#include <cstdio>
#include <sstream>

#include "exporter/mesh_writer.hpp"

namespace rf::cli {
namespace {

// A YAML double-quoted scalar (part names come from CAD files and may hold any character).
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
      q += buf;
      continue;
    }
    q += c;
  }
  return q + "\"";
}

}  // namespace

void write_part_surface(const importer::Part& part, const std::filesystem::path& path) {
  std::vector<Eigen::Vector3f> V(part.mesh.n_vertices());
  for (int v = 0; v < part.mesh.n_vertices(); ++v) {
    const Vec3 p_P = part.mesh.V.row(v).transpose();
    V[v] = part.X_WP.act(part.scale.cwiseProduct(p_P)).cast<float>();
  }
  std::vector<std::array<std::uint32_t, 3>> F(part.mesh.n_faces());
  for (int f = 0; f < part.mesh.n_faces(); ++f)
    for (int k = 0; k < 3; ++k) F[f][k] = static_cast<std::uint32_t>(part.mesh.F(f, k));
  exporter::write_mesh_file(path, "ply", {{part.name, &F, &V}});
}

std::string surfaces_yaml(const std::vector<BuiltSurface>& surfaces) {
  if (surfaces.empty()) return {};
  std::ostringstream y;
  y << "# The parts' surfaces, skinned onto their beams in the deformed outputs.\nsurfaces:\n";
  for (const auto& s : surfaces) {
    y << "  - {name: " << quoted(s.name) << ", mesh: " << quoted(s.mesh);
    if (s.branches.empty()) {
      y << ", beam: " << s.beam << "}\n";
    } else {
      y << ", beams: [";
      for (std::size_t k = 0; k < s.branches.size(); ++k) y << (k ? ", " : "") << s.branches[k];
      y << "]}\n";
    }
  }
  return y.str();
}

}  // namespace rf::cli
