// model/referenced_files.hpp — the files a model file refers to (profile tables, surface meshes), so that
// what is recorded about a model (its hash in summary.json, `run --reuse`) covers what it reads, not only
// its own text.
#pragma once
#include <string>
#include <vector>

#include "model/spec.hpp"

namespace rf::model {

/// The files `spec` refers to, in the order of the file, each once, resolved from the folder of spec.file
/// (as the reader resolves them): joints' motion and force tables, loads' profile tables, surfaces' meshes.
std::vector<std::string> referenced_files(const Spec& spec);

}  // namespace rf::model
