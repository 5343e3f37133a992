// cli/design_pool.cpp — fork/exec of each design's `rodforge run`, reaped by polling waitpid: one loop that
// also watches the timeouts and the interruption, with no thread and no signal handler of its own.
#include "cli/design_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <thread>

#include "cli/run_solve.hpp"
#include "model/yaml_reader.hpp"

namespace rf::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// How long a stopped design has after SIGTERM to write what it has before SIGKILL.
constexpr double kGraceSeconds = 5.0;

struct Running {
  size_t index = 0;
  Clock::time_point start;
  bool stopped = false;  // SIGTERM sent (timeout or interrupt)
  bool timed_out = false;
  Clock::time_point stopped_at;
};

double seconds_running(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<std::string> design_arguments(const std::string& exe, const study::StudySpec& s, const study::Design& d,
                                          const fs::path& dir) {
  std::vector<std::string> a{exe, "run", s.base, "-o", dir.string(), "--outputs", "csv", "--reuse"};
  for (const auto& f : s.fixed) a.insert(a.end(), {"--set", f.first + "=" + model::detail::fmt(f.second)});
  for (size_t k = 0; k < s.parameters.size(); ++k)
    a.insert(a.end(), {"--set", s.parameters[k] + "=" + model::detail::fmt(d.values[k])});
  return a;
}

/// Starts one design, its output into DIR/log.txt; -1 when fork fails.
pid_t start_design(const std::vector<std::string>& args, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  fs::remove(dir / "run.json", ec);  // an earlier run's facts are not this run's
  const std::string log = (dir / "log.txt").string();
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) {
    if (pid > 0) ::setpgid(pid, pid);  // as the child does: whichever runs first, the group exists before a kill
    return pid;
  }
  ::setpgid(0, 0);  // a group of its own: a terminal's Ctrl-C reaches the study, which stops the designs itself
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
  }
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, 0);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::execv(argv[0], argv.data());
  const char msg[] = "rodforge study: error: cannot start the design's process\n";
  [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof msg - 1);
  ::_exit(kInternalError);
}

void stop(pid_t pid, Running& r, bool timed_out) {
  ::kill(-pid, SIGTERM);
  r.stopped = true;
  r.timed_out = timed_out;
  r.stopped_at = Clock::now();
}

}  // namespace

fs::path design_folder(const fs::path& out, const study::Design& d) { return out / "designs" / d.id; }

int run_and_wait(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (pid < 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string rodforge_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("rodforge") : self.string();
}

void run_design_pool(const study::StudySpec& s, const fs::path& out, const std::vector<size_t>& indices, int jobs,
                     const InterruptHandler& interrupt, const std::function<void(size_t, const DesignRun&)>& on_end) {
  const std::string exe = rodforge_executable();
  std::deque<size_t> queue(indices.begin(), indices.end());
  std::map<pid_t, Running> running;
  bool stopping = false;
  while (!queue.empty() || !running.empty()) {
    if (!stopping && interrupt.signal_received()) {
      stopping = true;
      queue.clear();  // what has not started stays not run
      for (auto& [pid, r] : running) stop(pid, r, false);
    }
    while (!queue.empty() && static_cast<int>(running.size()) < jobs) {
      const size_t i = queue.front();
      queue.pop_front();
      const fs::path dir = design_folder(out, s.designs[i]);
      const pid_t pid = start_design(design_arguments(exe, s, s.designs[i], dir), dir);
      if (pid < 0) {
        DesignRun run;
        run.exit_code = kInternalError;
        std::ofstream(dir / "log.txt") << "rodforge study: error: cannot start a process: " << std::strerror(errno)
                                       << "\n";
        write_design_run(dir, run);
        on_end(i, run);
        continue;
      }
      running[pid] = Running{i, Clock::now(), false, false, {}};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = running[pid];
      running.erase(pid);
      ::kill(-pid, SIGKILL);  // anything the design left in its group
      DesignRun run;
      run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      run.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      run.timed_out = r.timed_out;
      run.interrupted = r.stopped && !r.timed_out;
      run.wall_seconds = seconds_running(r.start);
      write_design_run(design_folder(out, s.designs[r.index]), run);
      on_end(r.index, run);
      continue;  // reap the next one at once
    }
    for (auto& [rp, r] : running) {
      if (!r.stopped && s.timeout_seconds > 0.0 && seconds_running(r.start) > s.timeout_seconds)
        stop(rp, r, true);
      else if (r.stopped && seconds_running(r.stopped_at) > kGraceSeconds)
        ::kill(-rp, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace rf::cli
