// solver/input_names.cpp — input names to Inputs slots (see input_names.hpp).
#include "solver/input_names.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/diagnostics.hpp"

namespace rf::solver {
namespace {

std::string comma_list(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

// (beam name, model-file load) of each active-stress load, in load order.
std::vector<std::pair<std::string, int>> actuation_items(const Model& model) {
  std::vector<std::pair<std::string, int>> out;
  for (const BeamActuation& a : model.actuations) {
    if (a.elements.empty() || a.source < 0) continue;
    const std::pair<std::string, int> item{model.beam_name[model.elem_beam[a.elements.front()]], a.source};
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  return out;
}

}  // namespace

std::vector<std::string> input_names(const Model& model) {
  std::vector<std::string> names;
  for (const Joint& j : model.joints) {
    if (has_coordinate(j.type) && !j.driven_rigidly()) names.push_back("joint." + j.name + ".force");
    if (j.drive == Joint::Drive::Motion) names.push_back("joint." + j.name + ".target");
  }
  for (int i = 0; i < model.n_load_items; ++i) names.push_back("load." + std::to_string(i));
  for (const auto& [beam, item] : actuation_items(model)) {
    const std::string name = "actuation." + beam;
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

InputSlot find_input(const Model& model, const std::string& name) {
  using Kind = InputSlot::Kind;
  const auto unknown = [&]() {
    const std::vector<std::string> names = input_names(model);
    const std::string guess = closest_match(name, names);
    return std::invalid_argument(
        "unknown input '" + name + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
        (names.empty() ? std::string("; the model takes none") : "; inputs: " + comma_list(names)));
  };
  if (name.rfind("joint.", 0) == 0) {
    const size_t dot = name.rfind('.');
    if (dot <= 6) throw unknown();
    const std::string joint = name.substr(6, dot - 6), what = name.substr(dot + 1);
    const auto it =
        std::find_if(model.joints.begin(), model.joints.end(), [&](const Joint& j) { return j.name == joint; });
    if (it == model.joints.end() || (what != "force" && what != "target")) throw unknown();
    const int jj = static_cast<int>(it - model.joints.begin());
    const Joint& j = *it;
    if (what == "force") {
      if (!has_coordinate(j.type))
        throw std::invalid_argument("input '" + name + "': joint '" + joint + "' is " + joint_type_name(j.type) +
                                    ", which has no coordinate to push on (only revolute and prismatic joints take a "
                                    "force)");
      if (j.driven_rigidly())
        throw std::invalid_argument("input '" + name + "': joint '" + joint +
                                    "' is rigidly driven, so a force on it only changes its reaction; set 'joint." +
                                    joint + ".target' instead");
      return {Kind::JointForce, jj};
    }
    if (j.drive != Joint::Drive::Motion)
      throw std::invalid_argument(
          "input '" + name + "': joint '" + joint +
          "' has no motion drive, so it has no prescribed coordinate (a 'drive: {type: motion}' gives one" +
          (has_coordinate(j.type) ? "; 'joint." + joint + ".force' pushes on it" : std::string()) + ")");
    return {Kind::JointTarget, jj};
  }
  if (name.rfind("load.", 0) == 0) {
    const std::string digits = name.substr(5);
    if (!digits.empty() && digits.size() < 9 &&
        std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) {
      const int i = std::stoi(digits);
      if (i < model.n_load_items) return {Kind::LoadLevel, i};
      throw std::invalid_argument("input '" + name + "': the model file has " + std::to_string(model.n_load_items) +
                                  (model.n_load_items == 1 ? " load (load.0)" : " loads") +
                                  (model.n_load_items > 1
                                       ? " (load.0 to load." + std::to_string(model.n_load_items - 1) + ")"
                                       : std::string()));
    }
    throw unknown();
  }
  if (name.rfind("actuation.", 0) == 0) {
    const std::string beam = name.substr(10);
    std::vector<int> items;
    for (const auto& [b, item] : actuation_items(model))
      if (b == beam) items.push_back(item);
    if (items.empty()) throw unknown();
    if (items.size() > 1) {
      std::string which;
      for (int i : items) which += (which.empty() ? "load." : ", load.") + std::to_string(i);
      throw std::invalid_argument("input '" + name + "': beam '" + beam + "' carries " + std::to_string(items.size()) +
                                  " active-stress loads; set one of them: " + which);
    }
    return {Kind::LoadLevel, items[0]};
  }
  throw unknown();
}

std::vector<double>& input_values(Inputs& in, InputSlot::Kind kind) {
  switch (kind) {
    case InputSlot::Kind::JointForce:
      return in.joint_force;
    case InputSlot::Kind::JointTarget:
      return in.joint_target;
    case InputSlot::Kind::LoadLevel:
      break;
  }
  return in.load_level;
}

const std::vector<double>& input_values(const Inputs& in, InputSlot::Kind kind) {
  return input_values(const_cast<Inputs&>(in), kind);
}

size_t input_count(const Model& model, InputSlot::Kind kind) {
  return kind == InputSlot::Kind::LoadLevel ? static_cast<size_t>(model.n_load_items) : model.joints.size();
}

void set_input_value(const Model& model, Inputs& inputs, const InputSlot& slot, double value) {
  std::vector<double>& v = input_values(inputs, slot.kind);
  if (v.empty()) v.assign(input_count(model, slot.kind), NAN);
  v[slot.index] = value;
}

}  // namespace rf::solver
