// fuzz/fuzz_model_file.cpp — libFuzzer target for the model-file loader: YAML parsing (with its guards against
// yaml-cpp's endless loop and deep nesting), the strict reader of every section, the run-size check and, when
// the model reads without errors and fits, compile_model. Seeded with the samples' model files.
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/compile_model.hpp"
#include "model/run_size.hpp"
#include "model/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = rf::model::read_spec_from_string(yaml, "fuzz.yaml", sink);
  if (sink.has_errors()) return 0;
  rf::model::RunSizeLimits limits;  // as the program checks, with the fuzzer's memory
  limits.memory_bytes = 512e6;
  rf::model::check_run_size(spec, rf::model::estimate_run_size(spec), limits, sink);
  if (!sink.has_errors()) (void)rf::model::compile_model(spec, sink);
  return 0;
}
