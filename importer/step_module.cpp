// importer/step_module.cpp — STEP import through a module loaded on demand. OpenCASCADE's libraries are
// built with immediate binding and their relocations cost about 60 ms at every program start (measured
// with callgrind: half of a whole `rodforge solve` of a small model); keeping them in a separate module
// (rf_step_module, importer/read_step.cpp) makes only the runs that read STEP load them.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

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

// The module: $RODFORGE_STEP_MODULE, else next to the program, else where the build put it.
Entry load_entry(std::string& tried) {
  static Entry entry = nullptr;
  static std::string searched;
  static bool done = false;
  if (!done) {
    done = true;
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("RODFORGE_STEP_MODULE")) candidates.push_back(env);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec && std::string(RODFORGE_STEP_MODULE_NAME).size() > 0) {
      candidates.push_back((exe.parent_path() / RODFORGE_STEP_MODULE_NAME).string());
      candidates.push_back((exe.parent_path() / ".." / "lib" / RODFORGE_STEP_MODULE_NAME).string());
    }
    if (std::string(RODFORGE_STEP_MODULE_PATH).size() > 0) candidates.push_back(RODFORGE_STEP_MODULE_PATH);
    for (const auto& c : candidates) {
      searched += (searched.empty() ? "" : ", ") + c;
      if (!std::filesystem::exists(c, ec)) continue;
      if (void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        if (auto f = reinterpret_cast<Entry>(::dlsym(h, "rf_importer_read_step_v1"))) {
          entry = f;
          break;
        }
      }
    }
  }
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
