// importer/read_in_child.cpp — runs a file reader in a forked child process (see read_in_child.hpp).
// The child's result comes back through a pipe in a small length-prefixed binary form written here: it
// never leaves this process pair, so a serialisation library would add a dependency and nothing else.
#include "importer/read_in_child.hpp"

#include <poll.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace rf::importer {
namespace {

constexpr uint32_t kEndMark = 0x52464f4b;  // "RFOK": the child wrote everything

bool write_all(int fd, const char* p, size_t size) {
  for (size_t at = 0; at < size;) {
    const ssize_t n = ::write(fd, p + at, size - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<size_t>(n);
  }
  return true;
}

// Writes straight to the result file: small items through a buffer, mesh arrays directly from the matrices
// (a 1M-triangle STL is 100 MB; an in-between copy of it costs more than the reading on a loaded machine).
class Writer {
 public:
  explicit Writer(int fd) : fd_(fd) {}
  void u32(uint32_t v) { raw(&v, sizeof v); }
  void str(const std::string& s) { u32(static_cast<uint32_t>(s.size())); raw(s.data(), s.size()); }
  void doubles(const double* p, size_t n) { raw(p, n * sizeof(double)); }
  void pose(const SE3& X) { doubles(X.R.data(), 9); doubles(X.p.data(), 3); }
  void raw(const void* p, size_t n) {
    if (n == 0) return;  // an empty Eigen matrix has no data pointer
    if (n > (1u << 16)) {
      flush();
      ok_ = ok_ && write_all(fd_, static_cast<const char*>(p), n);
      return;
    }
    buf_.append(static_cast<const char*>(p), n);
    if (buf_.size() > (1u << 16)) flush();
  }
  bool finish() {
    flush();
    return ok_;
  }

 private:
  void flush() {
    ok_ = ok_ && write_all(fd_, buf_.data(), buf_.size());
    buf_.clear();
  }
  int fd_;
  std::string buf_;
  bool ok_ = true;
};

class Reader {
 public:
  Reader(const char* data, size_t size) : b_(data, size) {}
  uint32_t u32() { uint32_t v; raw(&v, sizeof v); return v; }
  std::string str() { const uint32_t n = u32(); need(n); std::string s(b_.substr(at_, n)); at_ += n; return s; }
  void doubles(double* p, size_t n) { raw(p, n * sizeof(double)); }
  void pose(SE3& X) { doubles(X.R.data(), 9); doubles(X.p.data(), 3); }
  void raw(void* p, size_t n) {
    need(n);
    if (n > 0) std::memcpy(p, b_.data() + at_, n);
    at_ += n;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  void need(size_t n) const {
    if (b_.size() - at_ < n) throw std::runtime_error("incomplete");
  }
  std::string_view b_;
  size_t at_ = 0;
};

bool serialise(const Assembly& a, const DiagnosticSink& sink, int fd) {
  Writer w(fd);
  w.u32(static_cast<uint32_t>(sink.diagnostics().size()));
  for (const Diagnostic& d : sink.diagnostics()) {
    w.u32(d.severity == Severity::Error ? 1u : 0u);
    w.str(d.loc.file);
    w.u32(static_cast<uint32_t>(d.loc.line));
    w.u32(static_cast<uint32_t>(d.loc.column));
    w.str(d.message);
  }
  w.u32(static_cast<uint32_t>(a.parts.size()));
  for (const Part& p : a.parts) {
    w.str(p.name);
    w.str(p.source_file);
    w.pose(p.X_WP);
    w.doubles(p.scale.data(), 3);
    w.u32(static_cast<uint32_t>(p.mesh.V.rows()));
    w.u32(static_cast<uint32_t>(p.mesh.F.rows()));
    w.doubles(p.mesh.V.data(), static_cast<size_t>(p.mesh.V.size()));
    w.raw(p.mesh.F.data(), static_cast<size_t>(p.mesh.F.size()) * sizeof(int));
  }
  w.u32(static_cast<uint32_t>(a.frames.size()));
  for (const Frame& f : a.frames) {
    w.str(f.name);
    w.str(f.source_file);
    w.pose(f.X_WF);
  }
  w.u32(kEndMark);
  return w.finish();
}

// Fills `a` and `sink` from the child's bytes; false when they stop short (the child died while writing).
bool deserialise(const char* data, size_t size, Assembly& a, DiagnosticSink& sink) {
  try {
    Reader r(data, size);
    DiagnosticSink got;
    for (uint32_t n = r.u32(), k = 0; k < n; ++k) {
      const bool error = r.u32() != 0;
      SourceLoc loc;
      loc.file = r.str();
      loc.line = static_cast<int>(r.u32());
      loc.column = static_cast<int>(r.u32());
      std::string msg = r.str();
      if (error) got.error(loc, std::move(msg));
      else got.warning(loc, std::move(msg));
    }
    Assembly out;
    out.parts.resize(r.u32());
    for (Part& p : out.parts) {
      p.name = r.str();
      p.source_file = r.str();
      r.pose(p.X_WP);
      r.doubles(p.scale.data(), 3);
      const uint32_t nv = r.u32(), nf = r.u32();
      if (size / 24 < nv || size / 12 < nf) return false;  // counts beyond what was sent
      p.mesh.V.resize(nv, 3);
      p.mesh.F.resize(nf, 3);
      r.doubles(p.mesh.V.data(), static_cast<size_t>(p.mesh.V.size()));
      r.raw(p.mesh.F.data(), static_cast<size_t>(p.mesh.F.size()) * sizeof(int));
    }
    out.frames.resize(r.u32());
    for (Frame& f : out.frames) {
      f.name = r.str();
      f.source_file = r.str();
      r.pose(f.X_WF);
    }
    if (r.u32() != kEndMark || !r.done()) return false;
    for (const Diagnostic& d : got.diagnostics()) {
      if (d.severity == Severity::Error) sink.error(d.loc, d.message);
      else sink.warning(d.loc, d.message);
    }
    a = std::move(out);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

[[noreturn]] void run_child(const std::function<Assembly(DiagnosticSink&)>& read, const std::string& file, int result_fd,
                            int done_fd) {
  // Crashes end the child with their signal, for the parent to report: no sanitizer or fuzzer handler
  // (inherited from the parent) should treat them as the parent's.
  for (int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) ::signal(s, SIG_DFL);
  DiagnosticSink sink;
  Assembly a;
  try {
    a = read(sink);
  } catch (const std::exception& e) {
    sink.error({file}, std::string("reading failed: ") + e.what());
  }
  if (!serialise(a, sink, result_fd)) ::_exit(3);
  // "Done" before exiting: the parent reads the result while this process's memory is torn down.
  const char done = 'k';
  while (::write(done_fd, &done, 1) < 0 && errno == EINTR) {
  }
  ::_exit(0);  // no atexit handlers, no leak check: the parent owns the process's lifetime
}

}  // namespace

// The result goes through an in-memory file (memfd) that the child writes straight from its matrices and the
// parent maps when the child says it is done (one byte on the pipe, or the pipe's end when the child dies),
// so a large mesh (100 MB for a 1M-triangle STL) is copied once more in all, with no pipe round trips.
Assembly read_in_child(const std::function<Assembly(DiagnosticSink&)>& read, const std::string& file,
                       double time_limit_seconds, DiagnosticSink& sink) {
  const int result_fd = ::memfd_create("rodforge-read", MFD_CLOEXEC);
  if (result_fd < 0) return read(sink);
  int fds[2];
  if (::pipe(fds) != 0) {
    ::close(result_fd);
    return read(sink);
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {fds[0], fds[1], result_fd}) ::close(fd);
    return read(sink);
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(read, file, result_fd, fds[1]);
  }
  ::close(fds[1]);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(time_limit_seconds > 0 ? time_limit_seconds : 1e9);
  bool timed_out = false, done = false;
  for (;;) {  // until the child says done, its end of the pipe closes (it died) or the deadline
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(left * 1000.0 + 1.0, 1e9)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked at the top
    char c;
    const ssize_t n = ::read(fds[0], &c, 1);
    if (n < 0 && errno == EINTR) continue;
    done = n == 1;
    if (n <= 0 || done) break;  // done, or end of file
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  auto reap = [&] {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  };
  if (!done) reap();  // a child that is done is reaped after its result is read
  // The result is read in place from the in-memory file (mapped, so the 100 MB of a large mesh are not copied
  // once more before they go into the matrices).
  struct stat st {};
  const bool have_size = done && ::fstat(result_fd, &st) == 0 && st.st_size > 0;
  // MAP_POPULATE: one fault-in of the whole file instead of one page fault per 64 KiB.
  void* map = have_size ? ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE,
                                 result_fd, 0)
                        : MAP_FAILED;
  ::close(result_fd);
  Assembly a;
  if (timed_out) {
    sink.error({file}, "reading stopped after " + std::to_string(static_cast<int>(time_limit_seconds)) +
                           " s (the reader did not finish: a corrupted file, or raise the import time limit)");
  } else if (!done && WIFSIGNALED(status)) {
    sink.error({file}, std::string("the mesh reader (assimp) crashed on this file (") + ::strsignal(WTERMSIG(status)) +
                           "); the file is corrupted or uses something assimp cannot read");
  } else if (!done || map == MAP_FAILED ||
             !deserialise(static_cast<const char*>(map), static_cast<size_t>(st.st_size), a, sink)) {
    sink.error({file}, "the mesh reader (assimp) failed on this file (exit status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    a = {};
  }
  if (map != MAP_FAILED) ::munmap(map, static_cast<size_t>(st.st_size));
  if (done) reap();
  return a;
}

}  // namespace rf::importer
