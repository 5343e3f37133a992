// importer/read_assimp.cpp — assimp scenes to Parts and Frames (the only file that includes assimp).
#include "importer/read_assimp.hpp"

#include "importer/check_ply.hpp"
#include "importer/part_label.hpp"
#include "importer/read_in_child.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace rf::importer {
namespace {

constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_SortByPType;

// Files are read without post-processing first and their faces checked, because Debian's assimp keeps its
// asserts: a face with no index (a corrupted PLY, found by fuzz/fuzz_mesh_import) makes Triangulate abort().
const aiScene* post_process(Assimp::Importer& imp, const aiScene* scene, const std::string& file,
                            DiagnosticSink& sink) {
  if (!scene) return nullptr;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh) continue;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      bool bad = face.mNumIndices == 0 || !face.mIndices;
      for (unsigned k = 0; !bad && k < face.mNumIndices; ++k) bad = face.mIndices[k] >= mesh->mNumVertices;
      if (bad) {
        sink.error({file}, "corrupted mesh " + std::to_string(m) + ": face " + std::to_string(f) +
                               " has no vertices or refers to missing ones");
        return nullptr;
      }
    }
  }
  return imp.ApplyPostProcessing(kFlags);
}

void configure(Assimp::Importer& imp, const ImportOptions& options) {
  imp.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, options.keep_file_axes);
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

std::string unique_name(const std::string& base, std::set<std::string>& used) {
  std::string name = base;
  for (int k = 2; used.count(name); ++k) name = base + "#" + std::to_string(k);
  used.insert(name);
  return name;
}

struct SceneWalker {
  const aiScene* scene;
  const std::string& file;
  DiagnosticSink& sink;
  Assembly out;
  std::set<std::string> used;

  void walk(const aiNode* node, const aiMatrix4x4& X_parent, const std::string& parent_path, int depth) {
    if (depth > 256) {  // defensive: assimp builds trees, but a corrupted file must not recurse forever
      sink.error({file}, "scene graph deeper than 256 levels below '" + parent_path + "'; rest ignored");
      return;
    }
    const aiMatrix4x4 X = X_parent * node->mTransformation;
    std::string path;
    if (depth == 0) {
      path = "";
    } else {
      std::string nm = node->mName.length ? std::string(node->mName.C_Str()) : "";
      if (nm.empty() || nm[0] == '<')  // unnamed or assimp's placeholder ("<STL_BINARY>")
        nm = parent_path.empty() ? std::filesystem::path(file).stem().string() : "node";
      path = parent_path.empty() ? nm : parent_path + "/" + nm;
    }
    aiVector3D s, t;
    aiQuaternion q;
    X.Decompose(s, q, t);
    SE3 X_WN;
    X_WN.R = Quat(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    X_WN.p = Vec3(t.x, t.y, t.z);
    Vec3 scale(s.x, s.y, s.z);
    // A transform with shear does not split into rotation and scale: bake its linear part into the vertices.
    Mat3 L;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) L(r, c) = X[r][c];
    const bool exact = (X_WN.R * scale.asDiagonal() - L).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + L.norm());
    if (!exact) {
      X_WN.R.setIdentity();
      scale.setOnes();
    }
    if (node->mNumMeshes == 0 && depth > 0) out.frames.push_back({unique_name(path, used), X_WN, file});
    // All meshes of a node (sub-meshes, one per material or per CAD face) make one part.
    Part part;
    part.mesh.V.resize(0, 3);
    part.mesh.F.resize(0, 3);
    int bad = 0;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene->mNumMeshes) continue;
      const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
      if (!m || m->mNumVertices == 0 || !m->mVertices || !(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      const int v0 = part.mesh.n_vertices(), f0 = part.mesh.n_faces();
      part.mesh.V.conservativeResize(v0 + static_cast<int>(m->mNumVertices), 3);
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        Vec3 p(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z);
        if (!exact) p = L * p;
        part.mesh.V.row(v0 + static_cast<int>(v)) = p.transpose();
      }
      part.mesh.F.conservativeResize(f0 + static_cast<int>(m->mNumFaces), 3);
      int nf = f0;
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3 || !face.mIndices) continue;
        if (face.mIndices[0] >= m->mNumVertices || face.mIndices[1] >= m->mNumVertices ||
            face.mIndices[2] >= m->mNumVertices) {
          ++bad;
          continue;
        }
        part.mesh.F.row(nf++) << v0 + static_cast<int>(face.mIndices[0]), v0 + static_cast<int>(face.mIndices[1]),
            v0 + static_cast<int>(face.mIndices[2]);
      }
      part.mesh.F.conservativeResize(nf, 3);
    }
    if (part.mesh.n_vertices() > 0) {
      part.name = unique_name(path.empty() ? std::filesystem::path(file).stem().string() : path, used);
      part.source_file = file;
      part.X_WP = X_WN;
      part.scale = scale;
      if (bad) sink.error({file}, part_label(part.name, file) + std::to_string(bad) + " faces index missing vertices");
      out.parts.push_back(std::move(part));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      if (node->mChildren[c]) walk(node->mChildren[c], X, path, depth + 1);
  }
};

Assembly from_scene(const aiScene* scene, const Assimp::Importer& imp, const std::string& file,
                    DiagnosticSink& sink) {
  if (!scene) {
    std::string why = imp.GetErrorString();
    sink.error({file}, "cannot read the file as a mesh or scene (assimp: " + (why.empty() ? "unknown error" : why) + ")");
    return {};
  }
  if (!scene->mRootNode) {
    sink.error({file}, "the file holds no scene (assimp returned no nodes)");
    return {};
  }
  SceneWalker w{scene, file, sink, {}, {}};
  w.walk(scene->mRootNode, aiMatrix4x4(), "", 0);
  if (w.out.parts.empty())
    sink.error({file}, "the file holds no triangle geometry (" + std::to_string(scene->mNumMeshes) +
                           " meshes, none with triangles); an empty scene is not a model");
  return std::move(w.out);
}

// assimp 5.2.5's PLY reader loops forever on a header without "end_header" and runs past short bodies
// (found by fuzz/fuzz_mesh_import); PLY files are checked first (importer/check_ply.cpp), in this process.
bool reject_bad_ply(const char* data, size_t size, const std::string& file, DiagnosticSink& sink) {
  return looks_like_ply(data, size) && !check_ply(data, size, file, sink);
}

bool reject_bad_ply_file(const std::string& path, DiagnosticSink& sink) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(1 << 16, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<size_t>(std::max<std::streamsize>(0, in.gcount())));
  if (!looks_like_ply(bytes.data(), bytes.size())) return false;
  in.clear();  // the check walks the whole body
  in.seekg(0);
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return reject_bad_ply(bytes.data(), bytes.size(), path, sink);
}

// The assimp part of a read: what runs in the child process when options.isolate_reader.
Assembly read_file_here(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  Assimp::Importer imp;
  configure(imp, options);
  const int errors_before = sink.error_count();
  const aiScene* scene = post_process(imp, imp.ReadFile(path, 0), path, sink);
  if (!scene && sink.error_count() > errors_before) return {};
  return from_scene(scene, imp, path, sink);
}

Assembly read_memory_here(const void* data, size_t size, const std::string& hint, const std::string& name,
                          const ImportOptions& options, DiagnosticSink& sink) {
  Assimp::Importer imp;
  configure(imp, options);
  const int errors_before = sink.error_count();
  const aiScene* scene = post_process(imp, imp.ReadFileFromMemory(data, size, 0, hint.c_str()), name, sink);
  if (!scene && sink.error_count() > errors_before) return {};
  return from_scene(scene, imp, name, sink);
}

}  // namespace

Assembly read_assimp(const std::string& path, const ImportOptions& options, DiagnosticSink& sink) {
  if (reject_bad_ply_file(path, sink)) return {};
  if (!options.isolate_reader) return read_file_here(path, options, sink);
  return read_in_child([&](DiagnosticSink& s) { return read_file_here(path, options, s); }, path,
                       options.read_time_limit, sink);
}

Assembly read_assimp_from_memory(const void* data, size_t size, const std::string& hint, const std::string& name,
                                 const ImportOptions& options, DiagnosticSink& sink) {
  if (size == 0) {
    sink.error({name}, "the file is empty");
    return {};
  }
  if (reject_bad_ply(static_cast<const char*>(data), size, name, sink)) return {};
  if (!options.isolate_reader) return read_memory_here(data, size, hint, name, options, sink);
  return read_in_child([&](DiagnosticSink& s) { return read_memory_here(data, size, hint, name, options, s); }, name,
                       options.read_time_limit, sink);
}

}  // namespace rf::importer
