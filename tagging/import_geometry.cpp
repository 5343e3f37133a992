// tagging/import_geometry.cpp — the project's geometry files imported into one assembly.
#include "tagging/import_geometry.hpp"

#include <filesystem>
#include <map>
#include <string>

#include "importer/import_assembly.hpp"

namespace rf::tagging {
namespace {

// The import options of a `{file, unit, urdf_geometry, packages, deflection}` entry; nullopt after an error.
std::optional<importer::ImportOptions> read_options(const YAML::Node& e, ProjectYaml& y, const ProjectItems& found) {
  importer::ImportOptions io;
  io.urdf_geometry = importer::UrdfGeometry::Visual;
  io.density = 1000.0;  // rescaled to each part's material when the parts are selected
  if (e.IsScalar()) return io;
  if (const YAML::Node u = e["unit"]) {
    static const std::map<std::string, double> kUnits = {{"m", 1.0}, {"mm", 1e-3}, {"cm", 1e-2}, {"in", 0.0254}};
    if (auto it = kUnits.find(u.Scalar()); it != kUnits.end()) {
      io.unit = it->second;
    } else {
      const auto x = y.number(u, "geometry: unit (m, mm, cm, in or metres per file unit)");
      if (!x) return std::nullopt;
      if (!(*x > 0)) {
        y.error(u, "geometry: unit must be positive");
        return std::nullopt;
      }
      io.unit = *x;
    }
  }
  if (const YAML::Node ug = e["urdf_geometry"]) {
    const std::string s = ug.Scalar();
    if (s == "visual") io.urdf_geometry = importer::UrdfGeometry::Visual;
    else if (s == "collision") io.urdf_geometry = importer::UrdfGeometry::Collision;
    else {
      y.error(ug, "geometry: urdf_geometry must be visual or collision, not '" + s + "'");
      return std::nullopt;
    }
  }
  if (const YAML::Node pk = e["packages"]) {
    if (!pk.IsMap()) {
      y.error(pk, "geometry: packages: expected a map of package names to folders");
      return std::nullopt;
    }
    for (auto it = pk.begin(); it != pk.end(); ++it)
      io.package_dirs[it->first.Scalar()] = project_path(found, it->second.Scalar());
  }
  if (const YAML::Node d = e["deflection"]) {
    const auto x = y.number(d, "geometry: deflection");
    if (!x) return std::nullopt;
    io.step_linear_deflection = *x;
  }
  return io;
}

}  // namespace

void import_geometry(const YAML::Node& g, ProjectYaml& y, ProjectItems& found) {
  std::vector<YAML::Node> entries;
  if (g.IsSequence())
    for (size_t i = 0; i < g.size(); ++i) entries.push_back(g[i]);
  else
    entries.push_back(g);
  for (const YAML::Node& e : entries) {
    if (!e.IsScalar()) {
      if (!y.check_keys(e, "geometry", {"file", "unit", "urdf_geometry", "packages", "deflection"})) continue;
      if (!e["file"]) {
        y.error(e, "geometry: missing required key 'file'");
        continue;
      }
    }
    const std::string path = e.IsScalar() ? e.Scalar() : e["file"].Scalar();
    const auto io = read_options(e, y, found);
    if (!io) continue;
    const std::string full = project_path(found, path);
    if (!std::filesystem::exists(full)) {
      y.error(e.IsMap() ? e["file"] : e, "geometry: no such file '" + path + "' (looked for " + full + ")");
      continue;
    }
    importer::Assembly a = importer::import_assembly(full, *io, y.sink());
    importer::Assembly& all = found.assembly;
    for (auto& p : a.parts) {
      if (const importer::Part* other = all.find_part(p.name))
        y.error(e, "geometry: part name '" + p.name + "' of " + path + " is also a part of " + other->source_file +
                       "; part names must be unique across the project's geometry");
      all.parts.push_back(std::move(p));
    }
    for (auto& f : a.frames) all.frames.push_back(std::move(f));
    for (auto& j : a.joints) all.joints.push_back(std::move(j));
    for (auto& i : a.inertials) all.inertials.push_back(std::move(i));
  }
}

}  // namespace rf::tagging
