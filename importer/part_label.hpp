// importer/part_label.hpp — how messages name a part: "part 'arm/link1': ", or nothing when the part is
// named after its file (assimp names an OBJ's root node "finger.obj"), which the message already names.
#pragma once
#include <filesystem>
#include <string>

namespace rf::importer {

inline std::string part_label(const std::string& part_name, const std::string& source_file) {
  if (part_name == source_file || part_name == std::filesystem::path(source_file).filename().string()) return "";
  return "part '" + part_name + "': ";
}

}  // namespace rf::importer
