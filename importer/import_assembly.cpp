// importer/import_assembly.cpp — dispatch by file kind, unit conversion, coordinate checks, repair, mass.
#include "importer/import_assembly.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/format_number.hpp"
#include "common/regular_file.hpp"
#include "common/utf8.hpp"
#include "importer/mass_properties.hpp"
#include "importer/part_label.hpp"
#include "importer/read_assimp.hpp"
#include "importer/read_binary_stl.hpp"
#include "importer/read_step.hpp"
#include "importer/read_urdf.hpp"
#include "importer/repair_mesh.hpp"

namespace fs = std::filesystem;

namespace rf::importer {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  return lower(e.empty() ? e : e.substr(1));
}

std::string head_of(const std::string& path, size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<size_t>(std::max<std::streamsize>(0, in.gcount())));
  return s;
}

// The mesh format the first bytes of a file say it has, or "" when they say nothing clear.
std::string sniff_mesh_format(const std::string& head, uintmax_t size) {
  if (head.rfind("glTF", 0) == 0) return "glb";
  if (head.rfind("ply", 0) == 0) return "ply";
  if (head.rfind("PK\x03\x04", 0) == 0) return "3mf";
  if (head.find("<COLLADA") != std::string::npos) return "dae";
  if (head.rfind("solid", 0) == 0 && head.find("facet") != std::string::npos) return "stl";
  if (size >= 84 && head.size() >= 84) {  // binary STL: 80-byte header, triangle count, 50 bytes a triangle
    uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(head[80 + i]);
    if (84 + 50ull * n == size) return "stl";
  }
  return "";
}

bool is_step_ext(const std::string& e) { return e == "step" || e == "stp" || e == "p21"; }

}  // namespace

FileKind detect_file_kind(const std::string& path) {
  const std::string head = head_of(path, 512);
  if (head.find("ISO-10303-21") != std::string::npos) return FileKind::Step;
  if (head.find("<robot") != std::string::npos) return FileKind::Urdf;
  const std::string e = extension(path);
  if (is_step_ext(e)) return FileKind::Step;
  if (e == "urdf") return FileKind::Urdf;
  return FileKind::Mesh;
}

Assembly read_geometry_file(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  if (const std::string problem = regular_file_problem(path); !problem.empty()) {
    sink.error({path}, problem);
    return {};
  }
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (ec || size == 0) {
    sink.error({path}, "the file is empty");
    return {};
  }
  const std::string e = extension(path);
  switch (detect_file_kind(path)) {
    case FileKind::Step:
      if (!is_step_ext(e)) sink.warning({path}, "the file is STEP (ISO-10303-21), not '." + e + "'; reading it as STEP");
      return read_step(path, options, sink);
    case FileKind::Urdf: return read_urdf(path, options, sink);
    case FileKind::Mesh: break;
  }
  // A known mesh signature that contradicts the extension: read from memory with the right hint.
  const std::string head = head_of(path, 512);
  const std::string sniffed = sniff_mesh_format(head, size);
  const bool same = sniffed == e || (sniffed == "glb" && e == "gltf");
  if (is_exact_binary_stl(head.data(), head.size(), size)) {  // read here: see importer/read_binary_stl.cpp
    if (e != "stl") sink.warning({path}, "the content is stl, not '." + e + "'; reading it as stl");
    return read_binary_stl_file(path, sink);
  }
  if (e == "stl" && sniffed.empty()) {
    if (const std::string why = truncated_binary_stl(head, size); !why.empty()) {
      sink.error({path}, why);
      return {};
    }
  }
  if (!sniffed.empty() && !same && size < (1ull << 31)) {
    sink.warning({path}, "the content is " + sniffed + ", not '." + e + "'; reading it as " + sniffed);
    std::ifstream in(path, std::ios::binary);
    std::string data(static_cast<size_t>(size), '\0');
    in.read(data.data(), static_cast<std::streamsize>(size));
    return read_assimp_from_memory(data.data(), data.size(), sniffed, path, options, sink);
  }
  return read_assimp(path, options, sink);
}

void process_parts(Assembly& assembly, const ImportOptions& options, bool unit_known, DiagnosticSink& sink) {
  std::vector<Part> kept;
  kept.reserve(assembly.parts.size());
  for (Part& part : assembly.parts) {
    const SourceLoc loc{part.source_file};
    const std::string who = part_label(part.name, part.source_file);
    // Coordinates: NaN/inf and magnitudes that would overflow the mass integrals make a part unusable.
    int n_bad = 0;
    double max_abs = 0.0;
    for (int v = 0; v < part.mesh.n_vertices(); ++v)
      for (int k = 0; k < 3; ++k) {
        const double x = part.mesh.V(v, k);
        if (!std::isfinite(x)) ++n_bad;
        else max_abs = std::max(max_abs, std::abs(x));
      }
    if (n_bad > 0) {
      sink.error(loc, who + std::to_string(n_bad) + " coordinates are NaN or infinite; part dropped");
      continue;
    }
    const bool finite_pose = part.X_WP.R.allFinite() && part.X_WP.p.allFinite() && part.scale.allFinite();
    if (!finite_pose) {
      sink.error(loc, who + "its transform is NaN or infinite; part dropped");
      continue;
    }
    const double max_world = max_abs * part.scale.cwiseAbs().maxCoeff() + part.X_WP.p.cwiseAbs().maxCoeff();
    if (max_world > options.max_coordinate) {
      sink.error(loc, who + "coordinates reach " + format_significant(max_world, 4) + " (limit " +
                          format_significant(options.max_coordinate, 4) +
                          "); the file is corrupt or in the wrong unit; part dropped");
      continue;
    }
    if (part.mesh.n_faces() == 0) {
      sink.warning(loc, who + "no triangles; part dropped");
      continue;
    }
    if (options.repair) {
      part.repair = repair_mesh(part.mesh, options.weld_relative_tolerance);
      const RepairReport& r = part.repair;
      if (part.mesh.n_faces() == 0) {
        sink.error(loc, who + "all " + std::to_string(r.n_input_faces) +
                            " triangles have zero area (degenerate mesh); part dropped");
        continue;
      }
      if (!options.mass_properties && (r.n_boundary_loops > 0 || r.n_non_manifold_edges > 0))
        sink.warning(loc, who + "surface is not closed: " + std::to_string(r.n_boundary_loops) + " boundary loops (holes), " +
                              std::to_string(r.n_boundary_edges) + " boundary edges, " +
                              std::to_string(r.n_non_manifold_edges) + " non-manifold edges");
      if (r.n_non_orientable_shells > 0)
        sink.warning(loc, who + std::to_string(r.n_non_orientable_shells) + " shells cannot be oriented consistently");
    } else {
      part.repair = RepairReport{};
      part.repair.n_input_vertices = part.mesh.n_vertices();
      part.repair.n_input_faces = part.mesh.n_faces();
    }
    if (!unit_known) {
      const TriMesh W = world_mesh(part);
      const double diag = (W.V.colwise().maxCoeff() - W.V.colwise().minCoeff()).norm();
      if (diag > options.mm_warning_size)
        sink.warning(loc, who + format_significant(diag, 4) +
                              " m across, which is large for a robot part: if the file is in "
                              "millimetres, give the unit (--unit mm)");
    }
    kept.push_back(std::move(part));
  }
  assembly.parts = std::move(kept);
  if (!options.mass_properties) return;
  for (Part& part : assembly.parts) {
    const LinkInertial* inertial = nullptr;
    for (const auto& li : assembly.inertials)
      if (!part.urdf_link.empty() && li.link == part.urdf_link) inertial = &li;
    part.mass = compute_part_mass_properties(part, options, inertial, sink);
  }
}

// Names from CAD files become valid UTF-8 (common/utf8.hpp): they go on into YAML, JSON, SVG and file names.
static void make_names_utf8(Assembly& a, const std::string& path, DiagnosticSink& sink) {
  int n_changed = 0;
  std::string first;
  const auto fix = [&](std::string& name) {
    if (!first_invalid_utf8(name)) return;
    name = to_valid_utf8(name);
    if (n_changed++ == 0) first = name;
  };
  for (Part& p : a.parts) {
    fix(p.name);
    fix(p.urdf_link);
  }
  for (Frame& f : a.frames) fix(f.name);
  for (Joint& j : a.joints) {
    fix(j.name);
    fix(j.parent_link);
    fix(j.child_link);
  }
  for (LinkInertial& li : a.inertials) fix(li.link);
  if (n_changed > 0)
    sink.warning({path}, std::to_string(n_changed) + (n_changed == 1 ? " name is" : " names are") +
                             " not UTF-8 in the file; read as Windows-1252 (first: '" + first + "')");
}

static void apply_unit(Assembly& a, double u) {
  if (u == 1.0) return;
  for (auto& p : a.parts) {
    p.mesh.V *= u;
    p.X_WP.p *= u;
  }
  for (auto& f : a.frames) f.X_WF.p *= u;
}

Assembly import_assembly(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  const int errors_before = sink.error_count();
  Assembly a = read_geometry_file(path, options, sink);
  make_names_utf8(a, path, sink);
  std::error_code ec;
  const FileKind kind = fs::is_regular_file(path, ec) ? detect_file_kind(path) : FileKind::Mesh;
  bool unit_known = options.unit.has_value();
  if (kind == FileKind::Mesh) {
    apply_unit(a, options.unit.value_or(1.0));
  } else {
    if (options.unit && *options.unit != 1.0)
      sink.warning({path}, std::string("the unit option is ignored: ") +
                               (kind == FileKind::Step ? "STEP files declare their unit" : "URDF is in metres"));
    unit_known = kind == FileKind::Step;  // URDF mesh scales can still be forgotten: keep the size check
  }
  process_parts(a, options, unit_known, sink);
  if (a.parts.empty() && sink.error_count() == errors_before)
    sink.error({path}, "no usable geometry: every part was dropped");
  return a;
}

Assembly import_mesh_from_memory(const void* data, size_t size, const std::string& hint, const std::string& name,
                                 const ImportOptions& options, DiagnosticSink& sink) {
  const bool stl_hint = hint.empty() || lower(hint) == "stl";
  Assembly a = stl_hint && is_exact_binary_stl(static_cast<const char*>(data), size, size)
                   ? read_binary_stl(static_cast<const char*>(data), size, name, sink)
                   : read_assimp_from_memory(data, size, hint, name, options, sink);
  make_names_utf8(a, name, sink);
  apply_unit(a, options.unit.value_or(1.0));
  process_parts(a, options, options.unit.has_value(), sink);
  return a;
}

}  // namespace rf::importer
