// common/regular_file.cpp
#include "common/regular_file.hpp"

namespace rf {

std::string regular_file_problem(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    return "a symbolic link that leads back to itself (a loop of links)";
  if (ec == std::errc::permission_denied) return "permission denied on the way to it";
  if (ec || st.type() == std::filesystem::file_type::not_found) return "no such file";
  if (st.type() == std::filesystem::file_type::regular) return {};
  if (st.type() == std::filesystem::file_type::directory) return "a folder, not a file";
  return "not a regular file (a FIFO, socket or device)";
}

}  // namespace rf
