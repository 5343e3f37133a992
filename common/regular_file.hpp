// common/regular_file.hpp — what is wrong with a path a stage is about to read as a file: a FIFO would block
// the reader forever, a device such as /dev/zero never ends, a folder reads as empty. Every input file goes
// through this check before it is opened.
#pragma once
#include <filesystem>
#include <string>

namespace rf {

/// Empty when `path` is a regular file (symbolic links followed); otherwise why not: "no such file", "a
/// folder, not a file", "not a regular file (a FIFO, socket or device)", a loop of symbolic links.
std::string regular_file_problem(const std::filesystem::path& path);

}  // namespace rf
