// importer/read_in_child.hpp — runs a file reader in a forked child process, so that a crash, an abort() or an
// endless loop inside a third-party parser (assimp 5.2.5 has all three on corrupted files) becomes an error
// message naming the file instead of the end of the program.
#pragma once
#include <functional>
#include <string>

#include "common/diagnostics.hpp"
#include "importer/assembly.hpp"

namespace rf::importer {

/// Calls `read` in a child process and returns the parts and frames it produced, with its diagnostics
/// replayed into `sink`. The child is killed after `time_limit_seconds` (<= 0: no limit). When the child
/// dies or is killed, the result is empty and `sink` gets an error naming `file` and what happened.
/// Only Part::{name, mesh, X_WP, scale, source_file} and frames are carried back (what a mesh reader fills).
/// When no process can be forked, `read` runs in this process.
Assembly read_in_child(const std::function<Assembly(DiagnosticSink&)>& read, const std::string& file,
                       double time_limit_seconds, DiagnosticSink& sink);

}  // namespace rf::importer
