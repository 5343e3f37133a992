// cli/parse_unit.hpp — the `--unit` option of the commands that import files (inspect, build): a unit
// name (m, mm, cm, in) or a positive number of metres per file unit.
#pragma once
#include <string>

namespace rf::cli {

inline bool parse_unit(const std::string& u, double& out) {
  if (u == "m") out = 1.0;
  else if (u == "mm") out = 1e-3;
  else if (u == "cm") out = 1e-2;
  else if (u == "in") out = 0.0254;
  else {
    try {
      size_t n = 0;
      out = std::stod(u, &n);
      return n == u.size() && out > 0;
    } catch (...) {
      return false;
    }
  }
  return true;
}

}  // namespace rf::cli
