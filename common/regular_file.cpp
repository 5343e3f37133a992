// common/regular_file.cpp
#include "common/regular_file.hpp"

namespace rf {

std::string regular_file_problem(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || st.type() == std::filesystem::file_type::not_found) return "no such file";
  if (st.type() == std::filesystem::file_type::regular) return {};
  if (st.type() == std::filesystem::file_type::directory) return "a folder, not a file";
  return "not a regular file (a FIFO, socket or device)";
}

}  // namespace rf
