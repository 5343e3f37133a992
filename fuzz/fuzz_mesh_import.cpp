// fuzz/fuzz_mesh_import.cpp — libFuzzer target for the mesh import path: assimp parsing of any format,
// then the coordinate checks, repair_mesh and the mass properties. The first byte picks the format hint.
// assimp runs in a child process as in the program (importer/read_in_child), so its own crashes and hangs
// are errors here too; what the fuzzer reports is ours: the PLY check, the parent's side, repair, mass.
#include <cstddef>
#include <cstdint>
#include <string>

#include "importer/import_assembly.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kHints[] = {"", "stl", "obj", "ply", "off", "gltf", "glb", "3mf", "dae", "fbx"};
  if (size < 1) return 0;
  const std::string hint = kHints[data[0] % (sizeof(kHints) / sizeof(kHints[0]))];
  rf::DiagnosticSink sink;
  rf::importer::ImportOptions options;
  options.union_max_slabs = 256;  // keep each input fast
  options.read_time_limit = 5;    // below libFuzzer's -timeout, so only a hang in our code is reported
  (void)rf::importer::import_mesh_from_memory(data + 1, size - 1, hint, "fuzz-input", options, sink);
  return 0;
}
