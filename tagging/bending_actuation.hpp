// tagging/bending_actuation.hpp — pneumatic (or any pressure-like) bending of a soft part, from the project's
// `bending_actuation` load to the model's `active_stress` (tagging stage).
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "model/spec.hpp"
#include "tagging/project_yaml.hpp"
#include "topology/extract_beam.hpp"

namespace rf::tagging {

/// Resolves one `bending_actuation` item on beam `beam_name` (extracted as `beam`) into an active stress load
/// (beam, stations first..last, stress; its profile is the item's `profile`): from `moment` (world axes at the
/// reference state) and `axial_force`, from `pressure` with `chamber_area` and `lever_arm`, or from `pressure`
/// alone with the chamber taken from the holes of the sections (mean area and hole-centroid offset over the
/// stations cut through the cavity, which also bound the actuated length unless `from`/`to` say otherwise).
/// Problems are reported through `y` at the item's place; nullopt then. What was decided goes to `choices`.
std::optional<model::LoadSpec> resolve_bending_actuation(const YAML::Node& load, const std::string& ctx,
                                                         const std::string& beam_name,
                                                         const topology::ExtractedBeam& beam, ProjectYaml& y,
                                                         std::vector<std::string>& choices);

}  // namespace rf::tagging
