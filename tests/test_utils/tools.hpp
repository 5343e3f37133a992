// tests/test_utils/tools.hpp — the external readers some tests check outputs with (VTK, the Khronos glTF
// validator, ajv), and whether a missing one fails the test (in CI) or skips it (elsewhere).
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace rf::test {

inline const std::string kPython = "/usr/bin/python3";
inline const std::string kNode = "/usr/bin/node";

/// Running in CI: the environment has CI=true (.ci/run), where scripts/setup.sh installed every tool.
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::strcmp(ci, "true") == 0;
}

/// Debian's python3-vtk9, which tests/exporter/read_vtk.py reads VTK files with.
inline bool have_python_vtk() { return run_command(kPython + " -c 'import vtk' 2>/dev/null").exit_code == 0; }

/// node and the Khronos glTF validator (tools/validate_gltf.js; `npm ci` in tools/).
inline bool have_gltf_validator() {
  return std::filesystem::exists(kNode) && std::filesystem::exists(source_path("tools/node_modules/gltf-validator"));
}

/// node and ajv (tools/validate_model_schema.js; `npm ci` in tools/).
inline bool have_ajv() {
  return std::filesystem::exists(kNode) && std::filesystem::exists(source_path("tools/node_modules/ajv/dist/2020.js"));
}

}  // namespace rf::test

/// Fails the test when the tool is missing in CI (scripts/setup.sh installs it there), skips it elsewhere.
#define REQUIRE_TOOL(ok, what)                                                         \
  do {                                                                                 \
    if (!(ok)) {                                                                       \
      if (rf::test::in_ci()) FAIL() << what << " missing: run scripts/setup.sh";       \
      GTEST_SKIP() << what << " missing (scripts/setup.sh installs it)";               \
    }                                                                                  \
  } while (0)
