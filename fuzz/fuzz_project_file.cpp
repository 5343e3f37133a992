// fuzz/fuzz_project_file.cpp — libFuzzer target for the front of the project-file loader: YAML parsing, then the
// `parameters:` section and every `${...}` expression (muParser) substituted through the tree, as
// tagging/resolve_project.cpp does before it reads parts, joints and loads. Seeded with the samples' projects.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "model/read_spec_yaml.hpp"
#include "tagging/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  rf::DiagnosticSink sink;
  std::optional<YAML::Node> root = rf::model::parse_yaml_document(yaml, "fuzz.yaml", sink, "project file");
  if (!root) return 0;
  static const std::map<std::string, double> kOverrides = {{"pressure", 2e4}};  // `--set`, as in the samples
  (void)rf::tagging::substitute_parameters(*root, "fuzz.yaml", kOverrides, sink);
  return 0;
}
