// tagging/make_bodies.cpp — rigid parts grouped into rigid bodies with their mass properties.
#include "tagging/make_bodies.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "common/item_names.hpp"

namespace rf::tagging {
namespace {

// The mass of one body: the URDF link's inertial when the entry gives no material, else the meshes with the
// material (or at 1000 kg/m^3, to be rescaled to a given mass); nullopt after an error.
std::optional<BodyMass> body_mass(const YAML::Node& sel, const std::string& ctx,
                                  const std::vector<const importer::Part*>& members,
                                  const std::optional<PartMaterial>& mat, ProjectYaml& y, const ProjectItems& found) {
  const importer::LinkInertial* urdf = nullptr;
  if (!mat && !members[0]->urdf_link.empty())
    for (const auto& in : found.assembly.inertials)
      if (in.link == members[0]->urdf_link) urdf = &in;
  if (urdf) return BodyMass{urdf->mass, urdf->com_W, urdf->I_com_W, "the URDF inertial of link '" + urdf->link + "'"};
  if (!mat && !sel["mass"]) {
    y.error(sel, ctx + ": rigid part '" + members[0]->name + "' needs a material, a mass, or a URDF link inertial");
    return std::nullopt;
  }
  std::string failed;
  auto m = surfaces_mass(members, mat ? std::optional<double>(mat->density) : std::nullopt, failed);
  if (!m) {
    const importer::Part* p = *std::find_if(members.begin(), members.end(), [&](auto* q) { return q->name == failed; });
    y.error(sel, ctx + ": rigid part '" + p->name + "' has no mass properties: its surface is not closed (" +
                     std::to_string(p->repair.n_boundary_loops) + " hole(s), " +
                     std::to_string(p->repair.n_non_manifold_edges) +
                     " non-manifold edge(s)), so it encloses no volume; close the mesh in the CAD tool or export it "
                     "again as a closed solid");
  }
  return m;
}

}  // namespace

std::optional<BodyMass> surfaces_mass(const std::vector<const importer::Part*>& parts, std::optional<double> density,
                                      std::string& failed_part) {
  std::vector<const importer::MassProperties*> mp;
  for (const importer::Part* p : parts) {
    if (!p->mass) {
      failed_part = p->name;
      return std::nullopt;
    }
    mp.push_back(&*p->mass);
  }
  BodyMass b;
  const double scale = density ? *density / 1000.0 : 1.0;  // imported at 1000 kg/m^3
  for (const auto* m : mp) {
    b.mass += scale * m->mass;
    b.com += scale * m->mass * m->com_W;
  }
  b.com /= b.mass;
  for (const auto* m : mp) {  // parallel axis theorem to the common centre of gravity
    const Vec3 d = m->com_W - b.com;
    b.I += scale * (m->I_com_W + m->mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  }
  b.source = std::to_string(parts.size()) + " closed surface" + (parts.size() > 1 ? "s" : "") + " (" + mp[0]->method +
             ")" + (density ? " at " + short_number(*density) + " kg/m^3" : "");
  return b;
}

void make_bodies(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                 const std::optional<PartMaterial>& mat, const std::string& given_name, ProjectYaml& y,
                 ProjectItems& found) {
  // One body per selector name, else per URDF link, else per part.
  std::vector<std::pair<std::string, std::vector<const importer::Part*>>> groups;
  for (const importer::Part* p : parts) {
    const std::string key = !given_name.empty() ? given_name : !p->urdf_link.empty() ? p->urdf_link : p->name;
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == key; });
    if (g == groups.end()) groups.push_back({key, {p}});
    else g->second.push_back(p);
  }
  for (auto& [key, members] : groups) {
    PartItem it;
    it.kind = PartItem::Kind::Body;
    it.name = !given_name.empty() ? claim_name(found, given_name, sel["name"], y) : unique_item_name(key, found.used_names);
    it.parts = members;
    it.selected_at = y.loc(sel);
    auto m = body_mass(sel, ctx, members, mat, y, found);
    if (!m) continue;
    if (!(m->mass > 0)) {
      y.error(sel, ctx + ": rigid body '" + it.name + "' has no mass (" + m->source + ")");
      continue;
    }
    // Given values win over the geometry's: a mass scales the inertia with it (as another density would);
    // an inertia [Ixx, Iyy, Izz] is taken about the centre of gravity in world axes.
    if (sel["mass"]) {
      const auto given = y.number(sel["mass"], ctx + ": mass");
      if (!given || !(*given > 0)) {
        if (given) y.error(sel["mass"], ctx + ": mass must be positive");
        continue;
      }
      m->I *= *given / m->mass;
      m->mass = *given;
      m->source += ", mass given";
    }
    std::optional<Vec3> given_inertia;
    if (sel["inertia"]) {
      given_inertia = y.vec3(sel["inertia"], ctx + ": inertia");
      if (!given_inertia) continue;
      const Vec3& d = *given_inertia;
      const double slack = 1e-12 * d.sum();  // as the model reader allows
      if ((d.array() <= 0).any() || d.x() > d.y() + d.z() + slack || d.y() > d.z() + d.x() + slack ||
          d.z() > d.x() + d.y() + slack) {
        y.error(sel["inertia"], ctx + ": inertia: the principal moments must be positive, each at most the sum of "
                                      "the other two");
        continue;
      }
      m->source += ", inertia given";
    }
    // Principal axes, right-handed (world axes for a given inertia).
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (m->I + m->I.transpose()));
    Mat3 R = given_inertia ? Mat3::Identity() : Mat3(eig.eigenvectors());
    if (R.determinant() < 0) R.col(2) *= -1.0;
    const Quat q(R);
    model::RigidBodySpec body;
    body.src = it.selected_at;
    body.name = it.name;
    body.mass = m->mass;
    body.inertia = Mat3((given_inertia ? *given_inertia : Vec3(eig.eigenvalues().cwiseMax(1e-30))).asDiagonal());
    body.position = m->com;
    body.orientation = Quat(q.w(), q.x(), q.y(), q.z()).normalized();  // as the model reader takes [w, x, y, z]
    found.bodies.push_back(body);
    found.choices.push_back("rigid body '" + it.name + "': mass " + short_number(m->mass) + " kg at " + fmt_vec(m->com) +
                            " from " + m->source);
    for (const importer::Part* p : members) found.surfaces.push_back({p->name, it.name, false, world_mesh(*p), {}});
    register_item(found, std::move(it));
  }
}

}  // namespace rf::tagging
