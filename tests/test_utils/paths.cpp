// tests/test_utils/paths.cpp — the only test unit that knows the build's paths (RODFORGE_SOURCE_DIR,
// RODFORGE_EXE), so every other test unit compiles the same in every build tree.
#include "tests/test_utils/paths.hpp"

namespace rf::test {

std::filesystem::path source_dir() { return std::filesystem::path(RODFORGE_SOURCE_DIR); }

std::filesystem::path source_path(const std::string& relative) { return source_dir() / relative; }

std::filesystem::path real_data(const std::string& relative) {
  return source_dir() / ".." / "shared" / "data" / "real" / relative;
}

std::string rodforge_exe() { return RODFORGE_EXE; }

}  // namespace rf::test
