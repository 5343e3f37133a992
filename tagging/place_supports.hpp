// tagging/place_supports.hpp — supports placed on parts: a rigid part's body, a soft part's end, or the
// stations of a soft part in a box or near a plane; or a prescribed motion of one such point (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "tagging/project_items.hpp"

namespace rf::tagging {

/// What one `supports` entry becomes.
struct SupportPlacement {
  enum class Kind { AsWritten, Held, Moved, Failed } kind = Kind::AsWritten;
  std::vector<std::string> points;   // Held: a support at each of these model points; Moved: the one point
  std::string along;                 // Moved: translation | rotation (a prismatic or revolute joint to the ground)
};

/// One placement per entry of `supports` (AsWritten for entries in the model's own form, with `point`).
/// Problems go through `y`; regions resolved and motions go to found.choices.
std::vector<SupportPlacement> place_supports(const YAML::Node& supports, ProjectYaml& y, ProjectItems& found);

/// The name of the joint that makes the prescribed motion of `supports[index]`.
std::string motion_joint_name(size_t index);

}  // namespace rf::tagging
