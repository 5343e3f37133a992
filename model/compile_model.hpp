// model/compile_model.hpp — stage 3 output: resolves a Spec (names, references, shapes, loads) into the
// solver's integer-indexed Model. Every problem is reported with the YAML location of the item.
#pragma once
#include "common/diagnostics.hpp"
#include "solver/model.hpp"
#include "model/spec.hpp"

namespace rf::model {

/// Builds nodes, frames (parallel-transported along curved beams), elements with reference strains,
/// sections, rigid bodies, supports, lumped loads and named points. Errors go to `sink`.
solver::Model compile_model(const Spec& spec, DiagnosticSink& sink);

}  // namespace rf::model
