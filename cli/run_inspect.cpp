// cli/run_inspect.cpp — `rodforge inspect FILE`: import_assembly, then a report on stdout and the
// diagnostics on stderr.
#include "cli/run_inspect.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/parse_unit.hpp"
#include "cli/run_solve.hpp"
#include "common/diagnostics.hpp"
#include "common/format_number.hpp"
#include "importer/import_assembly.hpp"
#include "topology/separate_bodies.hpp"

namespace rf::cli {
namespace {

std::string num(double x) { return format_significant(x, 6); }
std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }
nlohmann::json jvec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json jmat(const Mat3& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}
nlohmann::json jpose(const SE3& X) {
  const Quat q(X.R);
  const double s = q.w() < 0 ? -1.0 : 1.0;
  return {{"p", jvec(X.p)}, {"q_wxyz", {s * q.w(), s * q.x(), s * q.y(), s * q.z()}}};
}

nlohmann::json to_json(const importer::Assembly& a, const DiagnosticSink& sink, const std::string& path) {
  nlohmann::json j;
  j["file"] = path;
  j["parts"] = nlohmann::json::array();
  for (const auto& p : a.parts) {
    const auto& r = p.repair;
    nlohmann::json jp{{"name", p.name},
                      {"source_file", p.source_file},
                      {"n_vertices", p.mesh.n_vertices()},
                      {"n_triangles", p.mesh.n_faces()},
                      {"X_WP", jpose(p.X_WP)},
                      {"scale", jvec(p.scale)}};
    if (!p.urdf_link.empty()) jp["urdf_link"] = p.urdf_link, jp["role"] = p.role;
    nlohmann::json shells = nlohmann::json::array();
    for (const auto& s : r.shells)
      shells.push_back({{"n_triangles", s.n_faces}, {"closed", s.closed}, {"signed_volume", s.signed_volume},
                        {"inside", s.parent}});
    jp["repair"] = {{"input_vertices", r.n_input_vertices}, {"input_triangles", r.n_input_faces},
                    {"welded_vertices", r.n_welded_vertices}, {"weld_tolerance", r.weld_tolerance},
                    {"degenerate_removed", r.n_degenerate_faces}, {"duplicates_removed", r.n_duplicate_faces},
                    {"flipped", r.n_flipped_faces}, {"boundary_edges", r.n_boundary_edges},
                    {"boundary_loops", r.n_boundary_loops}, {"non_manifold_edges", r.n_non_manifold_edges},
                    {"non_orientable_shells", r.n_non_orientable_shells},
                    {"overlapping_shells", r.n_overlapping_shells}, {"closed", r.closed()}, {"shells", shells}};
    jp["repair"]["separate_bodies"] = r.shells.size() > 1 ? topology::separate_bodies(p).size() : r.shells.size();
    if (p.mass)
      jp["mass_properties"] = {{"method", p.mass->method}, {"mass", p.mass->mass},   {"volume", p.mass->volume},
                               {"area", p.mass->area},     {"com_W", jvec(p.mass->com_W)},
                               {"I_com_W", jmat(p.mass->I_com_W)}};
    else
      jp["mass_properties"] = nullptr;
    j["parts"].push_back(jp);
  }
  j["frames"] = nlohmann::json::array();
  for (const auto& f : a.frames) j["frames"].push_back({{"name", f.name}, {"X_WF", jpose(f.X_WF)}});
  j["joints"] = nlohmann::json::array();
  for (const auto& jt : a.joints) {
    nlohmann::json jj{{"name", jt.name},          {"type", jt.type},        {"parent", jt.parent_link},
                      {"child", jt.child_link},   {"X_PJ", jpose(jt.X_PJ)}, {"X_WJ", jpose(jt.X_WJ)},
                      {"axis_J", jvec(jt.axis_J)}};
    if (jt.lower) jj["lower"] = *jt.lower;
    if (jt.upper) jj["upper"] = *jt.upper;
    if (jt.effort) jj["effort"] = *jt.effort;
    if (jt.velocity) jj["velocity"] = *jt.velocity;
    j["joints"].push_back(jj);
  }
  j["diagnostics"] = nlohmann::json::array();
  for (const auto& d : sink.diagnostics())
    j["diagnostics"].push_back({{"severity", d.severity == Severity::Error ? "error" : "warning"},
                                {"file", d.loc.file}, {"message", d.message}});
  j["errors"] = sink.error_count();
  return j;
}

void print_text(const importer::Assembly& a, const std::string& path, std::ostream& os) {
  os << path << ": " << a.parts.size() << " parts, " << a.frames.size() << " frames, " << a.joints.size()
     << " joints\n";
  for (const auto& p : a.parts) {
    const auto& r = p.repair;
    os << "part '" << p.name << "'" << (p.source_file != path ? " (" + p.source_file + ")" : "") << "\n"
       << "  " << p.mesh.n_faces() << " triangles, " << p.mesh.n_vertices() << " vertices; X_WP p = " << vec(p.X_WP.p);
    if (!p.X_WP.R.isIdentity(1e-12)) {
      const Eigen::AngleAxisd aa(p.X_WP.R);
      os << ", rotated " << num(aa.angle() * 180 / M_PI) << " deg about " << vec(aa.axis());
    }
    if (!p.scale.isOnes(0.0)) os << ", scale " << vec(p.scale);
    os << "\n  repair: welded " << r.n_welded_vertices << " of " << r.n_input_vertices << " vertices (tol "
       << num(r.weld_tolerance) << " m), removed " << r.n_degenerate_faces << " degenerate + " << r.n_duplicate_faces
       << " duplicate triangles, flipped " << r.n_flipped_faces << "\n  topology: " << r.shells.size() << " shells ("
       << (r.closed() ? "closed" : "open") << "), " << r.n_boundary_loops << " holes, " << r.n_non_manifold_edges
       << " non-manifold edges";
    int voids = 0;
    for (const auto& s : r.shells) voids += s.signed_volume < 0 && s.parent >= 0;
    if (voids) os << ", " << voids << " voids";
    if (r.n_overlapping_shells) os << ", " << r.n_overlapping_shells << " overlapping shells";
    if (r.shells.size() > 1)
      if (const size_t n = topology::separate_bodies(p).size(); n > 1)
        os << "; " << n << " separate bodies (shells that do not touch: as a soft part, " << n << " beams)";
    os << "\n";
    if (p.mass) {
      const auto& m = *p.mass;
      os << "  mass " << num(m.mass) << " kg, volume " << num(m.volume) << " m^3, area " << num(m.area)
         << " m^2, com_W " << vec(m.com_W) << " (" << m.method << ")\n"
         << "  I_com_W [kg m^2] = [" << vec(m.I_com_W.row(0).transpose()) << ", " << vec(m.I_com_W.row(1).transpose())
         << ", " << vec(m.I_com_W.row(2).transpose()) << "]\n";
    } else {
      os << "  mass: none\n";
    }
  }
  for (const auto& f : a.frames) os << "frame '" << f.name << "' p = " << vec(f.X_WF.p) << "\n";
  for (const auto& j : a.joints) {
    os << "joint '" << j.name << "' " << j.type << " " << j.parent_link << " -> " << j.child_link << ", axis "
       << vec(j.axis_J) << ", origin " << vec(j.X_PJ.p);
    if (j.lower && j.upper) os << ", limits [" << num(*j.lower) << ", " << num(*j.upper) << "]";
    os << "\n";
  }
}

}  // namespace

int run_inspect(const InspectOptions& o) {
  DiagnosticSink sink;
  importer::ImportOptions io;
  if (!o.unit.empty()) {
    double u = 1.0;
    if (!parse_unit(o.unit, u)) {
      std::cerr << "rodforge: error: --unit '" << o.unit << "' is not a unit (m, mm, cm, in, or metres per unit)\n";
      return kInputError;
    }
    io.unit = u;
  }
  // Mass properties scale with these: a non-positive or non-finite value would print a meaningless mass.
  for (const auto& [flag, value] : {std::pair<const char*, double>{"--density", o.density},
                                    {"--thickness", o.thickness}, {"--deflection", o.deflection}}) {
    if (!(value > 0) || !std::isfinite(value)) {
      std::cerr << "rodforge: error: " << flag << " " << value << ": must be a positive number\n";
      return kInputError;
    }
  }
  if (o.open_part == "given" && (!(o.mass > 0) || !std::isfinite(o.mass))) {
    std::cerr << "rodforge: error: --open-part given needs --mass, a positive number [kg] (got " << o.mass << ")\n";
    return kInputError;
  }
  io.density = o.density;
  io.open_part_advice = "choose a fallback: --open-part thin-shell with --thickness, or --open-part given with --mass";
  if (o.open_part == "none") io.open_part = importer::OpenPartFallback::None;
  else if (o.open_part == "thin-shell") io.open_part = importer::OpenPartFallback::ThinShell;
  else if (o.open_part == "given") io.open_part = importer::OpenPartFallback::Given;
  else {
    std::cerr << "rodforge: error: --open-part '" << o.open_part << "' (allowed: none, thin-shell, given)\n";
    return kInputError;
  }
  if (o.urdf_geometry == "visual") io.urdf_geometry = importer::UrdfGeometry::Visual;
  else if (o.urdf_geometry == "collision") io.urdf_geometry = importer::UrdfGeometry::Collision;
  else if (o.urdf_geometry == "both") io.urdf_geometry = importer::UrdfGeometry::Both;
  else {
    std::cerr << "rodforge: error: --urdf-geometry '" << o.urdf_geometry << "' (allowed: visual, collision, both)\n";
    return kInputError;
  }
  io.shell_thickness = o.thickness;
  io.given_mass = o.mass;
  io.step_linear_deflection = o.deflection;
  io.step_fuse_solids = o.fuse_solids;
  io.package_dirs = o.packages;
  io.repair = !o.no_repair;
  io.union_max_slabs = o.union_slabs;
  const importer::Assembly a = importer::import_assembly(o.path, io, sink);
  if (o.json) {
    std::cout << to_json(a, sink, o.path).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    print_text(a, o.path, std::cout);
  }
  std::cerr << sink.format_all();
  if (sink.has_errors()) {
    std::cerr << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in " << o.path << "\n";
    return kInputError;
  }
  return kOk;
}

}  // namespace rf::cli
