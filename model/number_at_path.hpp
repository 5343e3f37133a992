// model/number_at_path.hpp — one number of a parsed model file named by its path, to be changed before the
// file is read (`rodforge run MODEL.yaml --set joints.shoulder.stiffness=0.8`, the designs of a study whose
// base is a model file). The reader then checks the changed value as it checks any other, at its place.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

namespace rf::model {

/// A path is dot-separated segments: a map's key; in a list, an item's `name:` or its index from 0; in a list
/// of numbers, a component's index. `joints.shoulder.stiffness`, `beams.rod.section.EI2`, `loads.0.value.2`.
/// It must end at a number the file gives: what a path may change is what the file already says, so that a
/// misspelt key is reported instead of added.
/// Returns "" when `path` names a number of `root`, else what is wrong with it: the first segment that leads
/// nowhere, and what is there instead (the closest name suggested).
std::string number_path_problem(const YAML::Node& root, const std::string& path);

/// Sets the number at `path` to `value` (written so that it reads back exactly). Returns "" or, with `root`
/// unchanged, the problem of number_path_problem.
std::string set_number_at_path(YAML::Node& root, const std::string& path, double value);

}  // namespace rf::model
