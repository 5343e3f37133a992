// tagging/select_parts.hpp — the project's `parts:` section: each entry selects parts by name or pattern and
// gives them a role (soft: beams, rigid: bodies, ground), a material and options (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include "tagging/project_items.hpp"
#include "tagging/project_yaml.hpp"

namespace rf::tagging {

/// Selects the parts of found.assembly entry by entry (a part has exactly one role; a pattern takes what the
/// entries above left) and makes them into items (make_beams, make_bodies, the ground). `materials` is the
/// project's materials section. Parts no entry selects are left out, with a warning.
void select_parts(const YAML::Node& parts, const YAML::Node& materials, ProjectYaml& y, ProjectItems& found);

}  // namespace rf::tagging
