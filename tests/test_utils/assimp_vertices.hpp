// tests/test_utils/assimp_vertices.hpp — a written mesh file's vertices as assimp reads them back.
#pragma once
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <array>
#include <filesystem>
#include <vector>

namespace rf::test {

/// The vertices of a mesh file as assimp reads them (all meshes in order); empty when assimp cannot read it.
inline std::vector<std::array<float, 3>> assimp_vertices(const std::filesystem::path& file) {
  Assimp::Importer imp;
  const aiScene* s = imp.ReadFile(file.string(), 0);
  std::vector<std::array<float, 3>> V;
  if (!s) return V;
  for (unsigned m = 0; m < s->mNumMeshes; ++m)
    for (unsigned v = 0; v < s->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D& p = s->mMeshes[m]->mVertices[v];
      V.push_back({p.x, p.y, p.z});
    }
  return V;
}

}  // namespace rf::test
