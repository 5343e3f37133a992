// tagging/make_bodies.hpp — rigid parts made into rigid bodies: mass, centre of gravity and principal inertia
// from the closed surfaces and the material, from a URDF link's inertial, or as given (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "tagging/make_beams.hpp"
#include "tagging/project_items.hpp"

namespace rf::tagging {

/// Mass properties of a body about its centre of gravity, in world axes, and where they came from.
struct BodyMass {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 I = Mat3::Zero();
  std::string source;  // for choices.txt
};

/// The combined mass properties of `parts`, each imported at 1000 kg/m^3 and rescaled to `density` (or
/// kept, when no density is given); nullopt with the part's name when one has no closed surface.
std::optional<BodyMass> surfaces_mass(const std::vector<const importer::Part*>& parts, std::optional<double> density,
                                      std::string& failed_part);

/// One rigid `parts` entry `sel`: a body per given name, else per URDF link, else per part, into found.bodies
/// (with its principal axes as orientation), the parts' surfaces bound to it.
void make_bodies(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                 const std::optional<PartMaterial>& material, const std::string& given_name, ProjectYaml& y,
                 ProjectItems& found);

}  // namespace rf::tagging
