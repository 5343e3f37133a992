// model/referenced_files.cpp — see model/referenced_files.hpp.
#include "model/referenced_files.hpp"

#include <algorithm>
#include <filesystem>

namespace rf::model {

std::vector<std::string> referenced_files(const Spec& spec) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(fs::path(spec.file)).parent_path();
  std::vector<std::string> files;
  const auto add = [&](const std::string& ref) {
    if (ref.empty()) return;
    const std::string f = (folder / ref).lexically_normal().string();  // an absolute ref stays as it is
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  for (const JointSpec& j : spec.joints) add(j.motion_file), add(j.force_file);
  for (const LoadSpec& l : spec.loads) add(l.profile_file);
  for (const SurfaceSpec& s : spec.surfaces) add(s.mesh);
  for (const ControllerSpec& c : spec.controllers) add(c.gain_file);
  return files;
}

}  // namespace rf::model
