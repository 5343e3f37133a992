// importer/read_binary_stl.hpp — a direct reader for binary STL files, in this process.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"

namespace rf::importer {

/// True when `size` bytes starting with `head` (at least 84 bytes of it) are a binary STL: an 80-byte header,
/// a little-endian triangle count n, and exactly 84 + 50 n bytes in all. This is the test assimp itself uses
/// to choose its binary STL reader, so such files read the same here as there.
bool is_exact_binary_stl(const char* head, size_t head_size, uintmax_t size);

/// For a file that is binary (not ASCII "solid ...") but not exactly 84 + 50 n bytes: a message saying that it is
/// truncated (shorter than its header or its triangle count says) or has bytes past its last triangle; "" for a
/// file that does not look like a binary STL (e.g. ASCII), which assimp then reads. `head` is the file's start.
std::string truncated_binary_stl(const std::string& head, uintmax_t size);

/// Reads a binary STL (is_exact_binary_stl must hold) into one Part named after the file's stem, each
/// triangle with its own three corners as the file stores them (repair_mesh welds them), in file units.
/// Normals and attribute bytes are ignored, as assimp ignores them. A file with no triangle is an error.
Assembly read_binary_stl(const char* data, size_t size, const std::string& file, DiagnosticSink& sink);

/// The same from a file (mapped into memory).
Assembly read_binary_stl_file(const std::string& path, DiagnosticSink& sink);

}  // namespace rf::importer
