// tests/importer/importer_test_utils.hpp — temporary files and mesh helpers for the importer tests.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "importer/assembly.hpp"
#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace rf::importer::test {

namespace fs = std::filesystem;

inline fs::path temp_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_importer_test", name); }

inline fs::path write_file(const fs::path& dir, const std::string& name, const std::string& bytes) {
  const fs::path f = dir / name;
  std::ofstream(f, std::ios::binary) << bytes;
  return f;
}

using rf::test::real_data;

inline Vec3 box_min(const TriMesh& m) { return m.V.colwise().minCoeff().transpose(); }
inline Vec3 box_max(const TriMesh& m) { return m.V.colwise().maxCoeff().transpose(); }

/// Binary STL of the triangles of `m` (each triangle stores its own corners, as STL does).
inline std::string binary_stl(const TriMesh& m) {
  std::string s(80, ' ');
  auto put_u32 = [&](uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
  auto put_f = [&](float v) { s.append(reinterpret_cast<const char*>(&v), 4); };
  put_u32(static_cast<uint32_t>(m.n_faces()));
  for (int f = 0; f < m.n_faces(); ++f) {
    for (int k = 0; k < 3; ++k) put_f(0.f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put_f(static_cast<float>(m.V(m.F(f, k), c)));
    s.append(2, '\0');
  }
  return s;
}

/// ASCII STL of `m`.
inline std::string ascii_stl(const TriMesh& m, const std::string& name = "part") {
  std::string s = "solid " + name + "\n";
  for (int f = 0; f < m.n_faces(); ++f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
      s += "   vertex " + std::to_string(m.V(m.F(f, k), 0)) + " " + std::to_string(m.V(m.F(f, k), 1)) + " " +
           std::to_string(m.V(m.F(f, k), 2)) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

}  // namespace rf::importer::test
