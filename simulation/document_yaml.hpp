// simulation/document_yaml.hpp — library API, internal: a Document as the text of a model file for the model reader,
// one value per line, with the key path of each line, so that the reader's FILE:LINE:COL messages can name the path
// in the document instead.
#pragma once
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "rodforge/document.hpp"

namespace rodforge::detail {

/// How messages name a document built in code.
inline constexpr const char* kDocumentLabel = "model (built in code)";

struct DocumentYaml {
  std::string text;                // YAML in flow style (JSON-like), keys and strings quoted
  std::vector<std::string> paths;  // line i + 1's value: "beams[0].section.radius"; "" for the whole document
};

DocumentYaml document_yaml(const Document& doc);

/// A diagnostic about the text of `yaml` read under the name `file` as "model (built in code): PATH: error: ...",
/// a "(line N)" in its message as "(at PATH)"; one about another file as the CLI prints it.
std::string describe_diagnostic(const rf::Diagnostic& d, const std::string& file, const DocumentYaml& yaml);

}  // namespace rodforge::detail
