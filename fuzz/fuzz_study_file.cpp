// fuzz/fuzz_study_file.cpp — libFuzzer target for the study-file reader (study/read_study.cpp): YAML parsing,
// the keys, the designs generated (grids, tables, samples), the parameters and paths checked against the base,
// the criteria and their muParser expressions. The input is read as samples/studies/fuzz.yaml, so that the
// samples' relative bases (a project, a model file) resolve to real files. Seeded with the samples' studies.
#include <cstddef>
#include <cstdint>
#include <string>

#include "study/study_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  rf::DiagnosticSink sink;
  const rf::study::StudySpec s =
      rf::study::read_study_text(yaml, RODFORGE_SOURCE_DIR "/samples/studies/fuzz.yaml", sink);
  if (!sink.has_errors())
    for (const rf::study::Design& d : s.designs) {
      std::string error;
      (void)rf::study::design_parameters(s, d, error);  // the project's expressions under each design's values
      break;                                            // one design is enough: they differ only in their values
    }
  return 0;
}
