// common/load_module.cpp — modules loaded on demand (load_module.hpp).
#include "common/load_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace rf {

void* load_module_entry(const ModuleSearch& where, const char* symbol, std::string& searched) {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates;
  if (const char* file = where.env[0] ? std::getenv(where.env) : nullptr) candidates.push_back(file);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!where.name.empty()) {
    Dl_info self{};
    if (where.near && ::dladdr(where.near, &self) && self.dli_fname && fs::path(self.dli_fname) != exe)
      candidates.push_back((fs::path(self.dli_fname).parent_path() / where.name).string());
    if (!ec) {
      candidates.push_back((exe.parent_path() / where.name).string());
      candidates.push_back((exe.parent_path() / ".." / "lib" / where.name).string());
    }
  }
  if (!where.build_path.empty()) candidates.push_back(where.build_path);
  searched.clear();
  for (const std::string& c : candidates) {
    searched += (searched.empty() ? "" : ", ") + c;
    if (!fs::exists(c, ec)) continue;
    if (void* handle = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL))
      if (void* entry = ::dlsym(handle, symbol)) return entry;
  }
  return nullptr;
}

}  // namespace rf
