// fuzz/fuzz_urdf.cpp — libFuzzer target for the URDF reader: the input is written to a file (urdfdom and the
// mesh lookups read paths) and imported as the program does: the encoding and DTD checks, urdfdom's parse, the
// link tree placed at the zero configuration, primitive geometry, joints and inertials, then the part checks and
// mass properties. Seeded with the URDF sample.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "importer/import_assembly.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/rodforge_fuzz_urdf_" + std::to_string(::getpid()) + ".urdf";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  rf::DiagnosticSink sink;
  rf::importer::ImportOptions options;
  options.union_max_slabs = 256;  // keep each input fast
  options.read_time_limit = 5;    // below libFuzzer's -timeout
  (void)rf::importer::import_assembly(path, options, sink);
  return 0;
}
