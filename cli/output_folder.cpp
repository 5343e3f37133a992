// cli/output_folder.cpp — the output folder's lock, its stale temporaries and an earlier run's results.
#include "cli/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>

#include "exporter/atomic_file.hpp"

namespace rf::cli {
namespace {

namespace fs = std::filesystem;

// This process's command line, arguments separated by spaces (from /proc/self/cmdline).
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), {}), line;
  for (char c : raw) line += c == '\0' ? ' ' : c;
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

bool process_running(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

OutputLock::OutputLock(OutputLock&& other) noexcept : fd_(other.fd_), used_before_(other.used_before_) {
  other.fd_ = -1;
}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    used_before_ = other.used_before_;
    other.fd_ = -1;
  }
  return *this;
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock; the file stays, so that no second inode can be locked
}

std::optional<OutputLock> lock_output_folder(const std::string& dir, std::string& error) {
  try {
    exporter::ensure_directory(dir);
  } catch (const exporter::OutputError& e) {
    error = e.what();
    return std::nullopt;
  }
  const fs::path file = fs::path(dir) / ".rodforge.lock";
  std::error_code ec;
  const bool used_before = fs::exists(file, ec) || fs::exists(fs::path(dir) / "summary.json", ec);
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot open '" + file.string() + "': " + std::strerror(errno);
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::array<char, 4096> buf{};
    const ssize_t n = ::pread(fd, buf.data(), buf.size() - 1, 0);
    ::close(fd);
    if (err != EWOULDBLOCK) {
      error = "cannot lock '" + file.string() + "': " + std::strerror(err);
      return std::nullopt;
    }
    std::string holder(buf.data(), n > 0 ? static_cast<size_t>(n) : 0);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    error = "the output folder '" + dir + "' is being written by another rodforge (" +
            (holder.empty() ? std::string("a process that has just started") : "process " + holder) +
            "); wait for it to end, or choose another output folder";
    return std::nullopt;
  }
  const std::string holder = std::to_string(::getpid()) + ": " + own_command_line() + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, holder.data(), holder.size(), 0) < 0) {
    // The lock holds without its note; the other process's message then names no process.
  }
  OutputLock lock(fd, used_before);
  remove_stale_temporaries(dir);
  return lock;
}

int remove_stale_temporaries(const fs::path& dir) {
  static const std::regex kTemporary(R"(.+\.tmp\.([0-9]{1,9}))");
  int removed = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) continue;
    std::smatch m;
    const std::string name = it->path().filename().string();
    if (!std::regex_match(name, m, kTemporary)) continue;
    const long pid = std::stol(m[1].str());
    if (pid == ::getpid() || process_running(pid)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

bool clear_previous_results(const fs::path& dir) {
  // summary.json first: a removal that fails half-way leaves no summary claiming the rest.
  static const char* const kEntries[] = {"summary.json", "tables",    "vtk",         "beams.pvd",
                                         "surfaces.pvd", "modes.pvd", "modes",       "animation.glb",
                                         "meshes",       "plots",     "report.html", "geometry"};
  bool any = false;
  for (const char* entry : kEntries) {
    const fs::path p = dir / entry;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(p, ec))) continue;
    any = true;
    fs::remove_all(p, ec);
    if (ec) throw exporter::OutputError("cannot remove the earlier result '" + p.string() + "': " + ec.message());
  }
  return any;
}

std::string input_among_outputs(const std::vector<std::string>& inputs, const std::vector<fs::path>& outputs) {
  for (const std::string& input : inputs) {
    std::error_code ec;
    const fs::path in = fs::weakly_canonical(input, ec);
    if (ec) continue;
    for (const fs::path& output : outputs) {
      const fs::path o = fs::weakly_canonical(output, ec);
      if (ec) continue;
      // `in` is `o` or lies below it: compare component by component.
      auto i = in.begin(), k = o.begin();
      while (i != in.end() && k != o.end() && *i == *k) ++i, ++k;
      if (k == o.end()) return input;
    }
  }
  return {};
}

}  // namespace rf::cli
