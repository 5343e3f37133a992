// model/read_spec_yaml.hpp — the model reader's YAML entry points, for stages that prepare a model as a
// YAML tree before reading it (the tagging stage resolves a project file into one). Nodes keep the marks
// of the file they came from, so messages about them still name that file's lines and columns.
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "common/diagnostics.hpp"
#include "model/spec.hpp"

namespace rf::model {

/// Parses the first YAML document of `yaml` (guarded against yaml-cpp's endless loop on stray tokens); a
/// syntax error, an empty file or several documents are reported with `name` and the place. `what` names
/// the kind of file in messages ("model file", "project file"). nullopt when nothing usable was read.
std::optional<YAML::Node> parse_yaml_document(const std::string& yaml, const std::string& name, DiagnosticSink& sink,
                                              const std::string& what);

/// Reads a model from a parsed tree, exactly as read_spec does from a file called `name` (relative paths in
/// it, such as profile tables, are taken relative to that file's folder).
Spec read_spec_from_node(const YAML::Node& root, const std::string& name, DiagnosticSink& sink);

}  // namespace rf::model
