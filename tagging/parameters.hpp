// tagging/parameters.hpp — the project file's `parameters:` section and the `${...}` expressions that use it
// anywhere else in the file (tagging stage). Runs on the YAML tree before anything else reads it.
#pragma once
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "common/diagnostics.hpp"

namespace rf::tagging {

/// Reads `parameters:` (name: number, or a quoted "${...}" expression of the parameters above it), lets
/// `overrides` (name -> value, e.g. from `rodforge run --set`) replace given values, removes the section from
/// `root`, then replaces every `${expression}` in the tree's scalars: a scalar that is exactly one expression
/// becomes its number; `${...}` inside longer text is replaced by the number's text ("finger_${i}").
/// Expressions are muParser's (+ - * / ^, functions such as sin, sqrt, min; constants _pi and _e). An
/// unknown parameter, a bad expression or an override of a parameter the file does not define is reported
/// at its line and column. Returns the parameters' final values.
std::map<std::string, double> substitute_parameters(YAML::Node& root, const std::string& file,
                                                    const std::map<std::string, double>& overrides,
                                                    DiagnosticSink& sink);

}  // namespace rf::tagging
