// simulation/resolve_file.hpp — library API, internal: a model or project file resolved and compiled as
// `rodforge run FILE --set ...` does it, for Simulation and the in-memory analyses (include/rodforge/analysis.hpp).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "model/spec.hpp"
#include "rodforge/simulation.hpp"
#include "simulation/document_yaml.hpp"
#include "solver/model.hpp"

namespace rodforge::detail {

struct ResolvedFile {
  rf::model::Spec spec;
  std::vector<std::string> warnings;  // as the CLI prints them
};

/// Compiles into `model` (in place, as the CLI does). Throws Error with every error as the CLI prints it
/// ("FILE:LINE:COL: error: ...", one per line). With `document`, its text is read under the name `file` (where its
/// relative paths start) and its messages name key paths (detail::describe_diagnostic).
ResolvedFile resolve_file(const std::string& file, const std::map<std::string, double>& set, const Options& options,
                          rf::solver::Model& model, const DocumentYaml* document = nullptr);

}  // namespace rodforge::detail
