// importer/step_module.cpp — STEP import through a module loaded on demand. OpenCASCADE's libraries are
// built with immediate binding and their relocations cost about 60 ms at every program start (measured
// with callgrind: half of a whole `rodforge solve` of a small model); keeping them in a separate module
// (rf_step_module, importer/read_step.cpp) makes only the runs that read STEP load them.
#include <cstdlib>
#include <filesystem>

#include "common/load_module.hpp"
#include "importer/read_step.hpp"

#ifndef RODFORGE_STEP_MODULE_PATH
#define RODFORGE_STEP_MODULE_PATH ""
#endif
#ifndef RODFORGE_STEP_MODULE_NAME
#define RODFORGE_STEP_MODULE_NAME ""
#endif

namespace rf::importer {
namespace {

using Entry = void (*)(const std::string*, const ImportOptions*, DiagnosticSink*, Assembly*);

// The module: $RODFORGE_STEP_MODULE, else next to the shared library this code is in (an installed
// librodforge_simulation), else next to the program, else where the build put it.
Entry load_entry(std::string& tried) {
  static std::string searched;
  static const Entry entry =
      reinterpret_cast<Entry>(load_module_entry({"RODFORGE_STEP_MODULE", RODFORGE_STEP_MODULE_NAME,
                                                 RODFORGE_STEP_MODULE_PATH, reinterpret_cast<const void*>(&read_step)},
                                                "rf_importer_read_step_v1", searched));
  tried = searched;
  return entry;
}

}  // namespace

bool step_supported() {
  std::string tried;
  return load_entry(tried) != nullptr;
}

Assembly read_step(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  std::string tried;
  const Entry entry = load_entry(tried);
  if (!entry) {
    sink.error({path}, "STEP files need rodforge's OpenCASCADE module, which was not found (looked for: " +
                           (tried.empty() ? std::string("none configured") : tried) +
                           "); install libocct-data-exchange-dev and rebuild, or set RODFORGE_STEP_MODULE");
    return {};
  }
  Assembly out;
  entry(&path, &options, &sink, &out);
  return out;
}

}  // namespace rf::importer
