// tests/test_utils/obj_text.hpp — meshes as the text of an OBJ file, one named object (a part) per mesh.
#pragma once
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "importer/assembly.hpp"

namespace rf::test {

inline std::string obj_text(const std::vector<std::pair<std::string, importer::TriMesh>>& meshes) {
  std::ostringstream s;
  s.precision(17);
  int base = 1;
  for (const auto& [name, m] : meshes) {
    s << "o " << name << "\n";
    for (int i = 0; i < m.n_vertices(); ++i) s << "v " << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
    for (int f = 0; f < m.n_faces(); ++f)
      s << "f " << m.F(f, 0) + base << " " << m.F(f, 1) + base << " " << m.F(f, 2) + base << "\n";
    base += m.n_vertices();
  }
  return s.str();
}

}  // namespace rf::test
