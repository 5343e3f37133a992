// exporter/svg_to_png.cpp — PNG copies of the SVG plots, rendered by librsvg in a module loaded on the first plot
// (exporter/png_module.cpp), so that runs without PNG plots do not load librsvg, cairo and their dependencies.
#include "exporter/svg_to_png.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "common/load_module.hpp"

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
  static std::string searched;
  static const Entry entry =
      reinterpret_cast<Entry>(load_module_entry({"RODFORGE_PNG_MODULE", RODFORGE_PNG_MODULE_NAME,
                                                 RODFORGE_PNG_MODULE_PATH, reinterpret_cast<const void*>(&svg_to_png)},
                                                "rf_exporter_svg_to_png_v1", searched));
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
