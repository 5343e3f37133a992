// tagging/import_geometry.hpp — the project's `geometry:` section: every CAD, mesh or URDF file imported into
// one assembly of uniquely named parts (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include "tagging/project_items.hpp"
#include "tagging/project_yaml.hpp"

namespace rf::tagging {

/// Imports each entry of `geometry` (a file name, a `{file, unit, urdf_geometry, packages, deflection}` map,
/// or a list of them) into found.assembly; paths are relative to found.dir. Problems go through `y`.
void import_geometry(const YAML::Node& geometry, ProjectYaml& y, ProjectItems& found);

}  // namespace rf::tagging
