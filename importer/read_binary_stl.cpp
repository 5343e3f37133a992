// importer/read_binary_stl.cpp — binary STL straight into a TriMesh.
//
// Hand-written instead of going through assimp on purpose: a file of exactly 84 + 50 n bytes has a fixed
// layout that a reader checking its size cannot overrun or loop on, so it needs no child process
// (importer/read_in_child) — and handing a 1-million-triangle scene back from the child cost about 2 s of
// the 3 s budget (docs/benchmarks.md). Every other format, ASCII STL included, still goes through assimp.
#include "importer/read_binary_stl.hpp"

#include <algorithm>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <limits>

namespace rf::importer {
namespace {

uint32_t u32_le(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

float f32_le(const unsigned char* p) {
  const uint32_t bits = u32_le(p);
  float x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace

bool is_exact_binary_stl(const char* head, size_t head_size, uintmax_t size) {
  if (head_size < 84 || size < 84) return false;
  const uint64_t n = u32_le(reinterpret_cast<const unsigned char*>(head) + 80);
  return 84 + 50 * n == size;
}

std::string truncated_binary_stl(const std::string& head, uintmax_t size) {
  // ASCII STL starts with "solid" and is text; some binary headers also start with "solid", so a head whose first
  // 84 bytes are printable text is left to assimp.
  const size_t n_head = std::min<size_t>(head.size(), 84);
  const bool text = std::all_of(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(n_head), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == '\n' || u == '\r' || u == '\t' || (u >= 32 && u < 127);
  });
  if (text && head.rfind("solid", 0) == 0) return "";
  if (size < 84)
    return "truncated binary STL: " + std::to_string(size) + " bytes, shorter than the 84-byte header";
  const uint32_t n = u32_le(reinterpret_cast<const unsigned char*>(head.data()) + 80);
  const uintmax_t expected = 84 + 50 * static_cast<uintmax_t>(n);
  if (size < expected)
    return "truncated binary STL: the header counts " + std::to_string(n) + " triangles (" + std::to_string(expected) +
           " bytes) but the file has " + std::to_string(size) + " bytes (" + std::to_string((size - 84) / 50) +
           " whole triangles)";
  if (size > expected)
    return "binary STL with " + std::to_string(size - expected) + " bytes past its last triangle: the header counts " +
           std::to_string(n) + " triangles (" + std::to_string(expected) + " bytes)";
  return "";
}

Assembly read_binary_stl(const char* data, size_t size, const std::string& file, DiagnosticSink& sink) {
  Assembly out;
  if (!is_exact_binary_stl(data, size, size)) {
    sink.error({file}, "not a binary STL (the size is not 84 + 50 x the triangle count)");
    return out;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  const uint32_t count = u32_le(bytes + 80);
  if (count > static_cast<uint32_t>(std::numeric_limits<int>::max() / 3)) {  // corner indices must fit an int
    sink.error({file}, "the binary STL holds " + std::to_string(count) + " triangles, more than can be indexed");
    return out;
  }
  const int n = static_cast<int>(count);
  if (n == 0) {
    sink.error({file}, "the binary STL holds no triangle; an empty mesh is not a model");
    return out;
  }
  Part part;
  part.name = std::filesystem::path(file).stem().string();
  if (part.name.empty()) part.name = "stl";
  part.source_file = file;
  part.mesh.V.resize(3 * static_cast<Eigen::Index>(n), 3);
  part.mesh.F.resize(n, 3);
  for (int t = 0; t < n; ++t) {
    const unsigned char* rec = bytes + 84 + 50 * static_cast<size_t>(t) + 12;  // skip the normal
    for (int k = 0; k < 3; ++k) {
      const int v = 3 * t + k;
      for (int c = 0; c < 3; ++c) part.mesh.V(v, c) = f32_le(rec + 12 * k + 4 * c);
      part.mesh.F(t, k) = v;
    }
  }
  out.parts.push_back(std::move(part));
  return out;
}

Assembly read_binary_stl_file(const std::string& path, DiagnosticSink& sink) {
  // Mapped, not read into a buffer: a 1-million-triangle file is 50 MB that would be zeroed and copied.
  const int fd = ::open(path.c_str(), O_RDONLY);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || st.st_size <= 0) {
    if (fd >= 0) ::close(fd);
    sink.error({path}, "cannot read the file");
    return {};
  }
  const size_t size = static_cast<size_t>(st.st_size);
  void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (data == MAP_FAILED) {
    sink.error({path}, "cannot map the file into memory");
    return {};
  }
  ::madvise(data, size, MADV_SEQUENTIAL);
  Assembly a = read_binary_stl(static_cast<const char*>(data), size, path, sink);
  ::munmap(data, size);
  return a;
}

}  // namespace rf::importer
