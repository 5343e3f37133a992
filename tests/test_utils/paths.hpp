// tests/test_utils/paths.hpp — where the tests find the source tree, the shared real data and the built
// rodforge executable.
#pragma once
#include <filesystem>
#include <string>

namespace rf::test {

/// The repository's root folder.
std::filesystem::path source_dir();

/// `relative` under the repository's root (e.g. "samples/import/gripper.glb").
std::filesystem::path source_path(const std::string& relative);

/// `relative` under ../shared/data/real next to the repository (never copied into it; may be absent).
std::filesystem::path real_data(const std::string& relative);

/// The built rodforge executable (tests that run it also depend on the target).
std::string rodforge_exe();

}  // namespace rf::test

/// Skips the test when a real-data file is absent.
#define RF_REQUIRE_REAL(path)                                                  \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "real data not present: " << (path)
