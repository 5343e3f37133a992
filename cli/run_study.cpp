// cli/run_study.cpp — the local executor of a study: a pool of worker processes, each design one
// `rodforge run BASE --set ... --outputs csv --reuse -o DIR/designs/ID` in a process group of its own, so that a
// crash, a divergence or a hang stops only that design; the criteria are evaluated here, from its files.
#include "cli/run_study.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/interrupt.hpp"
#include "cli/output_folder.hpp"
#include "cli/run_solve.hpp"
#include "common/format_number.hpp"
#include "exporter/atomic_file.hpp"
#include "model/yaml_reader.hpp"
#include "study/study_results.hpp"
#include "study/study_spec.hpp"

namespace rf::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// How long a stopped design has after SIGTERM to write what it has before SIGKILL.
constexpr double kGraceSeconds = 5.0;
/// results.csv is rewritten at most this often while the study runs, so that a look at it shows progress.
constexpr double kTableIntervalSeconds = 2.0;

struct Running {
  size_t index = 0;
  Clock::time_point start;
  bool stopped = false;  // SIGTERM sent (timeout or interrupt)
  bool timed_out = false;
  Clock::time_point stopped_at;
};

std::string this_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("rodforge") : self.string();
}

std::vector<std::string> design_arguments(const std::string& exe, const study::StudySpec& s, const study::Design& d,
                                          const fs::path& dir) {
  std::vector<std::string> a{exe, "run", s.base, "-o", dir.string(), "--outputs", "csv", "--reuse"};
  for (const auto& f : s.fixed) a.insert(a.end(), {"--set", f.first + "=" + model::detail::fmt(f.second)});
  for (size_t k = 0; k < s.parameters.size(); ++k)
    a.insert(a.end(), {"--set", s.parameters[k] + "=" + model::detail::fmt(d.values[k])});
  return a;
}

/// Starts one design; its output goes to DIR/log.txt. -1 when fork fails.
pid_t start_design(const std::vector<std::string>& args, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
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
  const char msg[] = "rodforge study: cannot start the design's process\n";
  [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof msg - 1);
  ::_exit(kInternalError);
}

/// The first error line of a design's log, else its last line.
std::string log_message(const fs::path& dir) {
  std::ifstream in(dir / "log.txt");
  std::string line, last, first_error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (first_error.empty() && line.find("error") != std::string::npos) first_error = line;
  }
  return first_error.empty() ? last : first_error;
}

nlohmann::json read_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  nlohmann::json j;
  try {
    if (in) in >> j;
  } catch (const std::exception&) {
    j = nlohmann::json();
  }
  return j;
}

/// The outcome of a design whose process ended with `status` (waitpid's).
study::DesignOutcome outcome_of(const study::StudySpec& s, size_t i, const fs::path& dir, int wait_status,
                                const Running& r, double wall) {
  study::DesignOutcome out;
  out.wall_seconds = wall;
  const nlohmann::json summary = read_summary(dir);
  if (summary.is_object() && summary.contains("model")) out.model_hash = summary["model"].value("hash", "");
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  if (r.timed_out) {
    out.status = "timeout";
    out.message = "stopped after " + format_significant(s.timeout_seconds, 4) + " s (timeout); " +
                  (summary.is_object() ? summary.value("message", "") : std::string("no results"));
    return out;
  }
  if (r.stopped) return out;  // stopped by the study's interruption: not run
  {
    std::ifstream log(dir / "log.txt");
    std::stringstream text;
    text << log.rdbuf();
    out.reused = text.str().find("results of the same model kept") != std::string::npos;
  }
  if (code == kOk || code == kSolveFailed) {
    out.evaluation = study::evaluate_criteria(s, s.designs[i], dir);
    if (code == kSolveFailed) {
      out.status = "error";
      out.message = "the solve did not converge: " + summary.value("message", std::string("(no summary)"));
      if (!out.evaluation.message.empty()) out.message += "; " + out.evaluation.message;
    } else if (!out.evaluation.all_taken) {
      out.status = "error";
      out.message = out.evaluation.message;
    } else {
      out.status = out.evaluation.all_passed ? "passed" : "failed";
      out.message = out.evaluation.message;
    }
    return out;
  }
  out.status = "error";
  if (WIFSIGNALED(wait_status))
    out.message = std::string("the design's process was killed by signal ") + std::to_string(WTERMSIG(wait_status)) +
                  " (" + strsignal(WTERMSIG(wait_status)) + ")";
  else
    out.message = log_message(dir);
  if (out.message.empty()) out.message = "exit code " + std::to_string(code);
  return out;
}

std::string duration_text(double seconds) {
  if (seconds < 60) return format_significant(seconds, 2) + " s";
  const long s = std::lround(seconds);
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string((s % 3600) / 60) + " min";
}

void write_tables(const study::StudySpec& s, const std::vector<study::DesignOutcome>& outcomes, const fs::path& out) {
  exporter::write_file_atomically(out / "results.csv", study::results_csv(s, outcomes));
  exporter::write_file_atomically(out / "junit.xml", study::junit_xml(s, outcomes));
}

}  // namespace

int run_study(const StudyOptions& o) {
  DiagnosticSink sink;
  const study::StudySpec s = study::read_study(o.study_path, sink);
  for (const auto& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (sink.has_errors()) {
    std::cerr << "rodforge study: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in '"
              << o.study_path << "'; nothing run\n";
    return kInputError;
  }
  std::string error;
  const std::optional<OutputLock> lock = lock_output_folder(o.out_dir, error);
  if (!lock) {
    std::cerr << "rodforge study: " << error << "\n";
    return kOutputError;
  }
  const fs::path out(o.out_dir);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::string exe = this_executable();
  const bool terminal = !o.quiet && ::isatty(2);

  InterruptHandler interrupt;
  std::vector<study::DesignOutcome> outcomes(s.designs.size());
  std::deque<size_t> queue;
  for (size_t i = 0; i < s.designs.size(); ++i) queue.push_back(i);
  std::map<pid_t, Running> running;
  size_t done = 0, passed = 0, failed = 0, errors = 0, reused = 0;
  double busy_seconds = 0.0;  // wall time of the designs run, for the estimate of what is left
  const Clock::time_point study_start = Clock::now();
  Clock::time_point last_table = study_start;
  bool stopping = false;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };

  try {
    while (!queue.empty() || !running.empty()) {
      if (!stopping && interrupt.signal_received()) {
        stopping = true;
        for (auto& [pid, r] : running) {
          ::kill(-pid, SIGTERM);
          r.stopped = true;
          r.stopped_at = Clock::now();
        }
      }
      while (!stopping && !queue.empty() && static_cast<int>(running.size()) < jobs) {
        const size_t i = queue.front();
        queue.pop_front();
        const fs::path dir = out / "designs" / s.designs[i].id;
        const pid_t pid = start_design(design_arguments(exe, s, s.designs[i], dir), dir);
        if (pid < 0) {
          outcomes[i].status = "error";
          outcomes[i].message = std::string("cannot start a process: ") + std::strerror(errno);
          ++done;
          ++errors;
          continue;
        }
        running[pid] = Running{i, Clock::now(), false, false, {}};
      }
      if (stopping && !queue.empty()) queue.clear();  // what has not started stays not run

      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && running.count(pid)) {
        const Running r = running[pid];
        running.erase(pid);
        ::kill(-pid, SIGKILL);  // anything the design left in its group
        const double wall = seconds_since(r.start);
        const study::Design& d = s.designs[r.index];
        study::DesignOutcome& oc = outcomes[r.index];
        oc = outcome_of(s, r.index, out / "designs" / d.id, status, r, wall);
        if (!oc.status.empty()) {
          ++done;
          busy_seconds += wall;
          if (oc.status == "passed")
            ++passed;
          else if (oc.status == "failed")
            ++failed;
          else
            ++errors;
          if (oc.reused) ++reused;
        }
        if (!o.quiet && !terminal && !oc.status.empty())
          std::cerr << d.id << ": " << oc.status << (oc.reused ? " (results kept)" : "") << ", " << duration_text(wall)
                    << (oc.message.empty() ? "" : ": " + oc.message) << "\n";
        if (terminal) {
          const double per_design = done ? busy_seconds / static_cast<double>(done) : 0.0;
          const double left = per_design * static_cast<double>(queue.size() + running.size()) / jobs;
          std::cerr << "\r\033[K" << done << "/" << s.designs.size() << " designs: " << passed << " passed, " << failed
                    << " failed, " << errors << " errors"
                    << (done && !queue.empty() ? ", about " + duration_text(left) + " left" : "") << std::flush;
        }
        if (seconds_since(last_table) > kTableIntervalSeconds) {
          write_tables(s, outcomes, out);
          last_table = Clock::now();
        }
        continue;
      }
      for (auto& [rp, r] : running) {
        if (!r.stopped && s.timeout_seconds > 0.0 && seconds_since(r.start) > s.timeout_seconds) {
          ::kill(-rp, SIGTERM);
          r.stopped = r.timed_out = true;
          r.stopped_at = Clock::now();
        } else if (r.stopped && seconds_since(r.stopped_at) > kGraceSeconds) {
          ::kill(-rp, SIGKILL);
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    write_tables(s, outcomes, out);
  } catch (const exporter::OutputError& e) {
    for (const auto& [pid, r] : running) ::kill(-pid, SIGKILL);
    std::cerr << (terminal ? "\n" : "") << "rodforge study: " << e.what() << "\n";
    return kOutputError;
  }
  if (terminal) std::cerr << "\n";
  const size_t not_run = s.designs.size() - done;
  if (!o.quiet)
    std::cerr << "rodforge study: " << s.designs.size() << " designs in " << duration_text(seconds_since(study_start))
              << ": " << passed << " passed, " << failed << " failed, " << errors << " could not run"
              << (reused ? ", " + std::to_string(reused) + " kept from an earlier run" : "")
              << (not_run ? ", " + std::to_string(not_run) + " not run" : "")
              << "; results: " << (out / "results.csv").string() << "\n";
  if (const int sig = interrupt.signal_received()) {
    std::cerr << "rodforge study: interrupted by " << signal_name(sig) << "; the next run of the study takes up "
              << "from here\n";
    return 128 + sig;
  }
  if (errors) return 3;
  return failed ? 1 : 0;
}

int run_validate_study(const std::string& path) {
  DiagnosticSink sink;
  const study::StudySpec s = study::read_study(path, sink);
  for (const auto& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (sink.has_errors()) {
    std::cerr << "rodforge: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in '"
              << path << "'\n";
    return kInputError;
  }
  std::string params;
  for (const std::string& p : s.parameters) params += (params.empty() ? "" : ", ") + p;
  std::cout << path << ": valid study (" << s.designs.size() << " designs of " << params << " by " << s.designs_kind
            << ", " << s.criteria.size() << " criteria, base " << s.base << ")\n";
  return kOk;
}

}  // namespace rf::cli
