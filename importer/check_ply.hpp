// importer/check_ply.hpp — structural check of a PLY file before assimp reads it, so bad files give a message.
#pragma once
#include <cstddef>
#include <string>

#include "common/diagnostics.hpp"

namespace rf::importer {

/// True when assimp's PLY reader would take these bytes: the first line (after one leading line break,
/// which assimp skips) starts with "ply" in any case.
bool looks_like_ply(const char* data, size_t size);

/// Checks the header and walks the body of a PLY file the way assimp 5.2.5 reads it, and reports what it
/// would loop on forever (no "end_header" line: its header loop ignores end of file), run past (a binary
/// body shorter than its element counts and list lengths say) or allocate without bound (a huge element
/// count or list length on a short ASCII body). Each problem names `file` and the header line or the
/// element and instance. Returns true when assimp may be given the file.
bool check_ply(const char* data, size_t size, const std::string& file, DiagnosticSink& sink);

}  // namespace rf::importer
