// tagging/place_loads.hpp — loads placed on parts: point loads at a rigid part's body or a soft part's end,
// distributed loads along a soft part, and bending actuation of a soft part (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "model/spec.hpp"
#include "tagging/project_items.hpp"

namespace rf::tagging {

/// What one `loads` entry becomes.
struct LoadPlacement {
  enum class Kind { AsWritten, OnPart, Actuation, Failed } kind = Kind::AsWritten;
  std::string point;          // OnPart, a force or moment: the model point it acts at
  std::string beam;           // OnPart, a distributed load: the beam it acts along
  model::LoadSpec actuation;  // Actuation: the active stress (its profile is the entry's `profile`)
};

/// One placement per entry of `loads` (AsWritten for entries in the model's own form). Problems go through `y`.
std::vector<LoadPlacement> place_loads(const YAML::Node& loads, ProjectYaml& y, ProjectItems& found);

}  // namespace rf::tagging
