// cli/run_size_check.cpp — the input file's size and a run's estimated size against this machine.
#include "cli/run_size_check.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

namespace rf::cli {
namespace fs = std::filesystem;

namespace {

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// Free space where `dir` is (or would be: its nearest existing parent); 0 when unknown.
double free_disk_bytes(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  struct statvfs st {};
  if (p.empty() || ::statvfs(p.c_str(), &st) != 0) return 0.0;
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

}  // namespace

bool input_file_fits(const std::string& path, bool allow_large) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || allow_large || static_cast<double>(size) <= kMaxInputFileBytes) return true;
  std::cerr << path << ": error: the file is " << model::format_bytes(static_cast<double>(size))
            << "; a model or project file is at most " << model::format_bytes(kMaxInputFileBytes)
            << " (reading YAML takes about 100 times its size in memory); --allow-large reads it anyway\n";
  return false;
}

model::RunSizeEstimate check_run_fits(const model::Spec& spec, const RunSizeCheck& check, DiagnosticSink& sink) {
  const model::RunSizeEstimate estimate = model::estimate_run_size(spec);
  if (check.allow_large) return estimate;
  model::RunSizeLimits limits;
  limits.memory_bytes = 0.8 * physical_memory_bytes();  // the rest for the system and the page cache
  if (!check.out_dir.empty()) limits.disk_bytes = free_disk_bytes(check.out_dir);
  model::check_run_size(spec, estimate, limits, sink);
  return estimate;
}

std::string describe_run_size(const model::RunSizeEstimate& e) {
  return "stores " + std::to_string(e.stored_frames) + (e.stored_frames == 1 ? " frame" : " frames") + ", about " +
         model::format_bytes(e.output_bytes) + " of output";
}

bool worth_reporting(const model::RunSizeEstimate& e) { return e.stored_frames > 1000 || e.output_bytes > 1e9; }

}  // namespace rf::cli
