// exporter/sink.cpp — helpers shared by the sinks of a run.
#include "exporter/sink.hpp"

#include <cstdio>

namespace rf::exporter {

std::string frame_file_name(const char* prefix, int step, const std::string& ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s%06d%s", prefix, step, ext.c_str());
  return b;
}

std::vector<int> output_point_indices(const solver::Model& m, const std::vector<std::string>& names) {
  std::vector<int> index;
  if (!names.empty()) {
    for (const auto& name : names)
      for (int k = 0; k < static_cast<int>(m.points.size()); ++k)
        if (m.points[k].name == name) index.push_back(k);
    return index;
  }
  for (int k = 0; k < static_cast<int>(m.points.size()); ++k) {
    const std::string& n = m.points[k].name;
    const bool beam_end = (n.size() > 6 && n.compare(n.size() - 6, 6, ".start") == 0) ||
                          (n.size() > 4 && n.compare(n.size() - 4, 4, ".end") == 0);
    bool body = false;
    for (const auto& b : m.body_name) body |= (b == n);
    if (beam_end || body) index.push_back(k);
  }
  return index;
}

}  // namespace rf::exporter
