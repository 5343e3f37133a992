// cli/json_file.hpp — a JSON file another run wrote (summary.json, run.json, inputs.json), read without
// trusting it: what is absent, truncated or not JSON reads as null, which every caller treats as "no record".
#pragma once
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace rf::cli {

inline nlohmann::json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_discarded() ? nlohmann::json() : j;
}

}  // namespace rf::cli
