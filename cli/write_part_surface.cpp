// cli/write_part_surface.cpp — a part's surface as PLY next to the model file.
#include "cli/write_part_surface.hpp"

#include "exporter/mesh_writer.hpp"

namespace rf::cli {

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

}  // namespace rf::cli
