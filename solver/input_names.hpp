// solver/input_names.hpp — the names of the solver's inputs (state.hpp's Inputs), one naming for the model file's
// controllers, the library's Simulation::set_input and the Python module: "joint.NAME.force" (a revolute or
// prismatic joint's generalized force), "joint.NAME.target" (a motion drive's prescribed coordinate), "load.N" (the
// multiplier of the model file's loads[N]) and "actuation.BEAM" (the level of the one active-stress load on BEAM).
#pragma once
#include <string>
#include <vector>

#include "solver/controllers.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"

namespace rf::solver {

/// Every input the model takes, in the order: joints (force, target), loads, actuations.
std::vector<std::string> input_names(const Model& model);

/// The slot of an input name. Throws std::invalid_argument saying why the name takes nothing: an unknown name (with
/// the nearest known one and the list), a force on a joint without a coordinate or rigidly driven, a target on a
/// joint without a motion drive, a load index past the file's loads, a beam with several active-stress loads.
InputSlot find_input(const Model& model, const std::string& name);

/// The vector of `inputs` a slot's kind writes, and its size for the model.
std::vector<double>& input_values(Inputs& inputs, InputSlot::Kind kind);
const std::vector<double>& input_values(const Inputs& inputs, InputSlot::Kind kind);
size_t input_count(const Model& model, InputSlot::Kind kind);

/// Sets the input of `slot` to `value`, sizing its vector on first use (NaN: the model's own elsewhere).
void set_input_value(const Model& model, Inputs& inputs, const InputSlot& slot, double value);

}  // namespace rf::solver
