// importer/read_in_child.cpp — runs a file reader in a forked child process (see read_in_child.hpp).
// The child's result comes back through a pipe in a small length-prefixed binary form written here: it
// never leaves this process pair, so a serialisation library would add a dependency and nothing else.
#include "importer/read_in_child.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rf::importer {
namespace {

constexpr uint32_t kEndMark = 0x52464f4b;  // "RFOK": the child wrote everything

class Writer {
 public:
  void u32(uint32_t v) { raw(&v, sizeof v); }
  void str(const std::string& s) { u32(static_cast<uint32_t>(s.size())); raw(s.data(), s.size()); }
  void doubles(const double* p, size_t n) { raw(p, n * sizeof(double)); }
  void pose(const SE3& X) { doubles(X.R.data(), 9); doubles(X.p.data(), 3); }
  void raw(const void* p, size_t n) {
    if (n > 0) bytes.append(static_cast<const char*>(p), n);  // an empty Eigen matrix has no data pointer
  }
  std::string bytes;
};

class Reader {
 public:
  explicit Reader(const std::string& b) : b_(b) {}
  uint32_t u32() { uint32_t v; raw(&v, sizeof v); return v; }
  std::string str() { const uint32_t n = u32(); need(n); std::string s = b_.substr(at_, n); at_ += n; return s; }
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
  const std::string& b_;
  size_t at_ = 0;
};

std::string serialise(const Assembly& a, const DiagnosticSink& sink) {
  Writer w;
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
  return std::move(w.bytes);
}

// Fills `a` and `sink` from the child's bytes; false when they stop short (the child died while writing).
bool deserialise(const std::string& bytes, Assembly& a, DiagnosticSink& sink) {
  try {
    Reader r(bytes);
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
      if (bytes.size() / 24 < nv || bytes.size() / 12 < nf) return false;  // counts beyond what was sent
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

[[noreturn]] void run_child(const std::function<Assembly(DiagnosticSink&)>& read, const std::string& file, int fd) {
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
  const std::string bytes = serialise(a, sink);
  for (size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    at += static_cast<size_t>(n);
  }
  ::_exit(0);  // no atexit handlers, no leak check: the parent owns the process's lifetime
}

}  // namespace

Assembly read_in_child(const std::function<Assembly(DiagnosticSink&)>& read, const std::string& file,
                       double time_limit_seconds, DiagnosticSink& sink) {
  int fds[2];
  if (::pipe(fds) != 0) return read(sink);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return read(sink);
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(read, file, fds[1]);
  }
  ::close(fds[1]);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(time_limit_seconds > 0 ? time_limit_seconds : 1e9);
  std::string bytes;
  bool timed_out = false;
  char buf[1 << 16];
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(left * 1000.0 + 1.0, 1e9)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked at the top
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child closed the pipe (finished or died)
    bytes.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  Assembly a;
  if (timed_out) {
    sink.error({file}, "reading stopped after " + std::to_string(static_cast<int>(time_limit_seconds)) +
                           " s (the reader did not finish: a corrupted file, or raise the import time limit)");
  } else if (WIFSIGNALED(status)) {
    sink.error({file}, std::string("the mesh reader (assimp) crashed on this file (") + ::strsignal(WTERMSIG(status)) +
                           "); the file is corrupted or uses something assimp cannot read");
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !deserialise(bytes, a, sink)) {
    sink.error({file}, "the mesh reader (assimp) failed on this file (exit status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    a = {};
  }
  return a;
}

}  // namespace rf::importer
