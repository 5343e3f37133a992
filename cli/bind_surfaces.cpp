// cli/bind_surfaces.cpp — surfaces of the model file to a bound exporter::Skin.
#include "cli/bind_surfaces.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "importer/import_assembly.hpp"

namespace rf::cli {
namespace {

// Hash and equality of positions by their bits (welding "by position" without a tolerance: a mesh whose
// vertices were written once per triangle repeats them exactly).
struct Bits {
  std::uint64_t x, y, z;
  bool operator==(const Bits& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct BitsHash {
  std::size_t operator()(const Bits& b) const {
    std::uint64_t h = b.x * 0x9E3779B97F4A7C15ull;
    h ^= b.y * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= b.z * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
Bits bits(const Vec3& v) {
  Bits b;
  const double x = v.x() + 0.0, y = v.y() + 0.0, z = v.z() + 0.0;  // + 0.0 turns -0 into +0
  std::memcpy(&b.x, &x, 8);
  std::memcpy(&b.y, &y, 8);
  std::memcpy(&b.z, &z, 8);
  return b;
}

bool is_identity(const SE3& X, const Vec3& scale) {
  return X.R == Mat3::Identity() && X.p == Vec3::Zero() && scale == Vec3::Ones();
}

}  // namespace

bool read_surface_mesh(const std::string& path, const SourceLoc& at, const std::string& label, SurfaceMesh& out,
                       DiagnosticSink& sink) {
  importer::ImportOptions io;
  io.unit = 1.0;  // model files are in metres
  DiagnosticSink reader;
  const importer::Assembly a = importer::read_geometry_file(path, io, reader);
  for (const auto& d : reader.diagnostics()) {
    const std::string text = label + ": mesh '" + path + "': " + d.message;
    if (d.severity == Severity::Error) sink.error(at, text);
    else sink.warning(at, text);
  }
  if (reader.has_errors()) return false;
  std::unordered_map<Bits, std::uint32_t, BitsHash> index;
  out = {};
  for (const auto& part : a.parts) {
    const bool identity = is_identity(part.X_WP, part.scale);
    std::vector<std::uint32_t> map(part.mesh.n_vertices());
    for (int v = 0; v < part.mesh.n_vertices(); ++v) {
      const Vec3 p_P = part.mesh.V.row(v).transpose();
      const Vec3 p_W = identity ? p_P : part.X_WP.act(part.scale.cwiseProduct(p_P));
      const auto [it, inserted] = index.try_emplace(bits(p_W), static_cast<std::uint32_t>(out.V.size()));
      if (inserted) out.V.push_back(p_W);
      map[v] = it->second;
    }
    for (int f = 0; f < part.mesh.n_faces(); ++f) {
      const std::array<std::uint32_t, 3> t{map[part.mesh.F(f, 0)], map[part.mesh.F(f, 1)], map[part.mesh.F(f, 2)]};
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out.F.push_back(t);
    }
  }
  if (out.F.empty()) {
    sink.error(at, label + ": mesh '" + path + "' has no triangles");
    return false;
  }
  return true;
}

std::shared_ptr<const exporter::Skin> bind_surfaces(const model::Spec& spec, const solver::Model& model,
                                                    const exporter::WriterOptions& options, DiagnosticSink& sink) {
  if (spec.surfaces.empty()) return nullptr;
  const std::filesystem::path folder = std::filesystem::path(spec.file).parent_path();
  std::vector<int> beam_surface(model.beam_name.size(), -1);
  std::vector<exporter::SkinPart> body_parts, static_parts;
  std::vector<exporter::SkinPart> beam_parts(model.beam_name.size());
  std::vector<bool> beam_owner_slot(model.beam_name.size(), false);  // the first beam of its part
  for (std::size_t i = 0; i < spec.surfaces.size(); ++i) {
    const model::SurfaceSpec& s = spec.surfaces[i];
    const std::string label = "surfaces[" + std::to_string(i) + "] '" + s.name + "'";
    std::filesystem::path file(s.mesh);
    if (file.is_relative()) file = folder / file;
    SurfaceMesh mesh;
    if (!read_surface_mesh(file.string(), s.mesh_src, label, mesh, sink)) continue;
    if (s.on_ground()) {
      static_parts.push_back(exporter::bind_static_part(s.name, std::move(mesh.V), std::move(mesh.F)));
      continue;
    }
    // Targets: one body, or the beams (one, or the branches of a branched part).
    const bool to_body = !s.body.empty();
    const std::vector<std::string> targets = to_body ? std::vector<std::string>{s.body}
                                               : !s.beams.empty() ? s.beams : std::vector<std::string>{s.beam};
    const std::vector<std::string>& names = to_body ? model.body_name : model.beam_name;
    std::vector<int> indices;
    bool unknown = false;
    for (const auto& target : targets) {
      const auto it = std::find(names.begin(), names.end(), target);
      if (it == names.end()) {  // read_spec checked the name; a compiled model without it is a bug upstream
        sink.error(s.target_src, label + ": '" + target + "' is not in the compiled model");
        unknown = true;
        continue;
      }
      const int index = static_cast<int>(it - names.begin());
      if (to_body || model.beam_elem_num[index] > 0) indices.push_back(index);
    }
    if (unknown || indices.empty()) continue;
    if (to_body) {
      body_parts.push_back(exporter::bind_rigid_part(model, indices[0], s.name, std::move(mesh.V), std::move(mesh.F)));
      continue;
    }
    // The part takes the place of its first beam's generated surface in the output order; its other beams
    // have none.
    beam_parts[indices[0]] = exporter::bind_beams_part(model, indices, s.name, std::move(mesh.V), std::move(mesh.F));
    for (int b : indices) beam_surface[b] = static_cast<int>(i);
    beam_owner_slot[indices[0]] = true;
  }
  auto skin = std::make_shared<exporter::Skin>();
  for (std::size_t b = 0; b < model.beam_name.size(); ++b) {
    if (model.beam_elem_num[b] <= 0) continue;
    if (beam_surface[b] >= 0) {
      if (beam_owner_slot[b]) skin->parts.push_back(std::move(beam_parts[b]));
    } else {
      const exporter::BeamSection section =
          b < options.beam_sections.size() ? options.beam_sections[b] : exporter::BeamSection{};
      skin->parts.push_back(exporter::beam_surface(model, static_cast<int>(b), section, options.surface_segments,
                                                   options.rings_per_element));
    }
  }
  for (auto& p : body_parts) skin->parts.push_back(std::move(p));
  for (auto& p : static_parts) skin->parts.push_back(std::move(p));
  return skin;
}

}  // namespace rf::cli
