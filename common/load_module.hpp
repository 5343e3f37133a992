// common/load_module.hpp — the entry point of a module loaded on demand (the STEP reader's OpenCASCADE, the PNG
// plots' librsvg), so that runs which do not need a heavy dependency do not load it and pay its relocations.
#pragma once
#include <string>

namespace rf {

/// Where a module is looked for, in order: the file named by the environment variable `env` (if set), `name` next
/// to the shared library that holds the address `near` (an installed librodforge_simulation, when that is not the
/// program), `name` next to the program and in its ../lib, then `build_path` (where the build put it; "" for none).
struct ModuleSearch {
  const char* env = "";
  std::string name;
  std::string build_path;
  const void* near = nullptr;
};

/// The address of `symbol` in the first of those files that loads (dlopen, RTLD_NOW | RTLD_LOCAL) and has it, or null;
/// `searched` lists the paths tried, comma separated, for the message that says it was not found.
void* load_module_entry(const ModuleSearch& where, const char* symbol, std::string& searched);

}  // namespace rf
