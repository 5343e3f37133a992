// exporter/svg_to_png.cpp — PNG copies of the SVG plots, rendered by librsvg in a module loaded on the first plot
// (exporter/png_module.cpp), so that runs without PNG plots do not load librsvg, cairo and their dependencies.
#include "exporter/svg_to_png.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#ifndef RODFORGE_PNG_MODULE_PATH
#define RODFORGE_PNG_MODULE_PATH ""
#endif
#ifndef RODFORGE_PNG_MODULE_NAME
#define RODFORGE_PNG_MODULE_NAME ""
#endif

namespace rf::exporter {
namespace {

using Entry = bool (*)(const std::string*, double, std::string*, std::string*);

// The module: $RODFORGE_PNG_MODULE, else next to the shared library this code is in (an installed
// librodforge_simulation), else next to the program, else where the build put it.
Entry load_entry(std::string& tried) {
  static Entry entry = nullptr;
  static std::string searched;
  static bool done = false;
  if (!done) {
    done = true;
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("RODFORGE_PNG_MODULE")) candidates.push_back(env);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    Dl_info self{};
    if (std::string(RODFORGE_PNG_MODULE_NAME).size() > 0 &&
        ::dladdr(reinterpret_cast<const void*>(&load_entry), &self) && self.dli_fname &&
        std::filesystem::path(self.dli_fname) != exe)
      candidates.push_back((std::filesystem::path(self.dli_fname).parent_path() / RODFORGE_PNG_MODULE_NAME).string());
    if (!ec && std::string(RODFORGE_PNG_MODULE_NAME).size() > 0) {
      candidates.push_back((exe.parent_path() / RODFORGE_PNG_MODULE_NAME).string());
      candidates.push_back((exe.parent_path() / ".." / "lib" / RODFORGE_PNG_MODULE_NAME).string());
    }
    if (std::string(RODFORGE_PNG_MODULE_PATH).size() > 0) candidates.push_back(RODFORGE_PNG_MODULE_PATH);
    for (const auto& c : candidates) {
      searched += (searched.empty() ? "" : ", ") + c;
      if (!std::filesystem::exists(c, ec)) continue;
      if (void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        if (auto f = reinterpret_cast<Entry>(::dlsym(h, "rf_exporter_svg_to_png_v1"))) {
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

std::string svg_to_png(const std::string& svg, double scale) {
  std::string tried;
  const Entry entry = load_entry(tried);
  if (!entry)
    throw std::runtime_error("PNG plots need rodforge's librsvg module, which was not found (looked for: " +
                             (tried.empty() ? std::string("none configured") : tried) +
                             "); set RODFORGE_PNG_MODULE or leave png out of the plots");
  std::string png, error;
  if (!entry(&svg, scale, &png, &error)) throw std::runtime_error(error);
  return png;
}

}  // namespace rf::exporter
