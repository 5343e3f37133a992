// tagging/place_joints.hpp — joints placed on parts: the frame from a position, a marker, a URDF joint or the
// contact of two parts, and each side that names a part turned into a model point (tagging pass); and the URDF
// joints that no project joint stands for.
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "tagging/project_items.hpp"

namespace rf::tagging {

/// What the project adds to one `joints` entry to make it the model's joint.
struct JointPlacement {
  std::optional<Vec3> position;            // joint origin (from the marker, URDF joint or contact)
  std::optional<Vec3> axis;                // written when the frame came from a source, or inferred
  std::optional<Vec3> x_axis;              // a marker's x axis, unless the entry gives one
  std::optional<std::string> type;         // the URDF joint's, when the entry gives none
  std::optional<std::string> a, b;         // model points of sides that name parts (or URDF links)
  std::vector<std::string> drop;           // project keys that the model's joint does not have
};

/// One placement per entry of `joints` (empty ones for entries that are not maps). Problems go through `y`;
/// the frames' sources go to found.choices, the URDF joints the entries stand for to found.referenced_urdf.
std::vector<JointPlacement> place_joints(const YAML::Node& joints, ProjectYaml& y, ProjectItems& found);

/// Writes a placement into its entry (generated values carry no YAML mark; the entry's own keep theirs).
void apply_joint_placement(YAML::Node entry, const JointPlacement& placement);

/// The URDF joints of found.assembly that no project joint stands for, between the items their links became,
/// into found.urdf_joints (floating ones and those of unselected links left out, with a warning).
void add_urdf_joints(ProjectYaml& y, ProjectItems& found);

}  // namespace rf::tagging
