// tests/test_utils/process.hpp — running a program and reading files back, for end-to-end tests.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_utils/paths.hpp"

namespace rf::test {

struct ProcessResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs `command` through the shell, capturing stdout and, unless merge_stderr is false, stderr.
inline ProcessResult run_command(const std::string& command, bool merge_stderr = true) {
  ProcessResult r;
  FILE* p = ::popen((command + (merge_stderr ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs the built rodforge executable with `args` (see run_command).
inline ProcessResult run_rodforge(const std::string& args, bool merge_stderr = true) {
  return run_command(rodforge_exe() + " " + args, merge_stderr);
}

/// The process's temporary folders (fresh_temp_dir's PREFIX_PID), removed at exit when every test passed: ctest
/// runs each test in a process of its own, and thousands of them would otherwise pile up. A failure keeps them to
/// look into.
inline std::vector<std::filesystem::path>& temp_roots_to_remove() {
  static std::vector<std::filesystem::path>* roots = [] {
    static const pid_t owner = ::getpid();  // a forked child that exits leaves its parent's folders alone
    std::atexit([] {
      // Registered after GoogleTest's singleton was built, so this runs before it is destroyed.
      if (::getpid() != owner || ::testing::UnitTest::GetInstance()->Failed()) return;
      std::error_code ec;
      for (const auto& root : temp_roots_to_remove()) std::filesystem::remove_all(root, ec);
    });
    return new std::vector<std::filesystem::path>();  // never freed: the atexit handler reads it last
  }();
  return *roots;
}

/// A fresh, empty folder under the system's temporary directory, unique to this process and `name`.
inline std::filesystem::path fresh_temp_dir(const std::string& prefix, const std::string& name) {
  const auto root = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
  auto& roots = temp_roots_to_remove();
  if (std::find(roots.begin(), roots.end(), root) == roots.end()) roots.push_back(root);
  const auto d = root / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string read_text(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A CSV table with a header row, as rows of column -> text (no quoting: rodforge's tables have none).
inline std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace rf::test
