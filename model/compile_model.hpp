// model/compile_model.hpp — stage 3 output: resolves a Spec (names, references, shapes, loads) into the
// solver's integer-indexed Model. Every problem is reported with the YAML location of the item.
#pragma once
#include "common/diagnostics.hpp"
#include "model/spec.hpp"
#include "solver/model.hpp"
#include "solver/state_space.hpp"

namespace rf::model {

/// Builds nodes, frames (parallel-transported along curved beams), elements with reference strains,
/// sections, rigid bodies, supports, lumped loads and named points. Errors go to `sink`.
solver::Model compile_model(const Spec& spec, DiagnosticSink& sink);

/// The inputs and outputs of a linearize analysis (spec.analysis.linearize) on the model compile_model made of the
/// spec, which checked their names; each named as in the model file ("joint shoulder", "load 0", "actuation rod",
/// "point arm.end position", "joint shoulder", "beam rod element 3 strain"; the rows add their component: "x", "q",
/// "q_dot", "axial" ...).
std::vector<solver::LinearInput> linear_inputs(const Spec& spec, const solver::Model& model);
std::vector<solver::LinearOutput> linear_outputs(const Spec& spec, const solver::Model& model);

}  // namespace rf::model
