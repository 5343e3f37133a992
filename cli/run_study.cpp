// cli/run_study.cpp — the `study` command: the study file read, DIR locked, the designs run by the chosen
// executor, their outcomes made from what each design's worker recorded (run.json) and its files, so that
// both executors, and `--collect`, tabulate the same way.
#include "cli/run_study.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli/design_outcome.hpp"
#include "cli/design_pool.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_folder.hpp"
#include "cli/run_solve.hpp"
#include "common/format_number.hpp"
#include "exporter/atomic_file.hpp"
#include "study/study_report.hpp"
#include "study/study_results.hpp"
#include "study/study_spec.hpp"

namespace rf::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// results.csv is rewritten at most this often while the study runs, so that a look at it shows progress.
constexpr double kTableIntervalSeconds = 2.0;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

/// The designs `keep` names (worst:K, failed, all) among those whose run left results to export.
std::vector<size_t> designs_to_keep(const study::StudySpec& s, const std::vector<study::DesignOutcome>& outcomes,
                                    const fs::path& out, const std::string& keep) {
  std::vector<size_t> chosen;
  const bool all = keep == "all", failed_only = keep == "failed";
  const size_t worst = keep.rfind("worst:", 0) == 0 ? std::stoul(keep.substr(6)) : 0;
  for (size_t i : study::worst_first(s, outcomes)) {
    const study::DesignOutcome& o = outcomes[i];
    if (o.status.empty() || !fs::exists(design_folder(out, s.designs[i]) / "tables")) continue;
    if (failed_only && o.status == "passed") continue;
    if (!all && !failed_only && chosen.size() >= worst) break;
    chosen.push_back(i);
  }
  return chosen;
}

/// The full outputs (VTK series, animated GLB, plots and report) of the designs `keep` names, by `rodforge
/// export` of their tables into their folders. False when one could not be written (its log names why).
bool export_kept_designs(const StudyOptions& o, const study::StudySpec& s,
                         const std::vector<study::DesignOutcome>& outcomes) {
  if (o.keep.empty()) return true;
  const fs::path out(o.out_dir);
  bool ok = true;
  for (size_t i : designs_to_keep(s, outcomes, out, o.keep)) {
    const fs::path dir = design_folder(out, s.designs[i]);
    const int rc = run_and_wait({rodforge_executable(), "export", dir.string(), "--format", "vtk,glb,report", "-q"},
                                dir / "log.txt");
    if (rc != kOk) {
      std::cerr << "rodforge study: " << s.designs[i].id << ": its full outputs could not be written (exit code " << rc
                << "; " << (dir / "log.txt").string() << ")\n";
      ok = false;
    } else if (!o.quiet) {
      std::cerr << "rodforge study: " << s.designs[i].id << " (" << outcomes[i].status << "): full outputs in "
                << dir.string() << "\n";
    }
  }
  return ok;
}

/// A design's outcome from what is in its folder: its recorded run, else nothing (not run).
study::DesignOutcome recorded_outcome(const study::StudySpec& s, size_t i, const fs::path& out) {
  const fs::path dir = design_folder(out, s.designs[i]);
  if (const std::optional<DesignRun> run = read_design_run(dir)) return design_outcome(s, i, dir, *run);
  return {};
}

struct Counts {
  size_t passed = 0, failed = 0, errors = 0, reused = 0, not_run = 0;
  explicit Counts(const std::vector<study::DesignOutcome>& outcomes) {
    for (const auto& o : outcomes) add(o, 1);
  }
  /// `o` counted once more (by = 1) or once less (by = -1): a design that ends moves from not run to its status.
  void add(const study::DesignOutcome& o, int by) {
    size_t& n = o.status == "passed" ? passed : o.status == "failed" ? failed : o.status.empty() ? not_run : errors;
    n += static_cast<size_t>(by);  // (unsigned wrap-around undoes an earlier add exactly)
    if (o.reused) reused += static_cast<size_t>(by);
  }
  int exit_code() const { return errors || not_run ? kOutputError : failed ? 1 : 0; }
};

void print_summary(const study::StudySpec& s, const std::vector<study::DesignOutcome>& outcomes, const fs::path& out,
                   double seconds) {
  const Counts c(outcomes);
  std::cerr << "rodforge study: " << s.designs.size() << " designs"
            << (seconds > 0 ? " in " + duration_text(seconds) : "") << ": " << c.passed << " passed, " << c.failed
            << " failed, " << c.errors << " could not run"
            << (c.reused ? ", " + std::to_string(c.reused) + " kept from an earlier run" : "")
            << (c.not_run ? ", " + std::to_string(c.not_run) + " not run" : "")
            << "; results: " << (out / "results.csv").string() << "\n";
}

/// The designs to run: all of them, or with `retry_failed` those whose recorded outcome is not passed or failed.
std::vector<size_t> designs_to_run(const study::StudySpec& s, const fs::path& out, bool retry_failed) {
  std::vector<size_t> indices;
  for (size_t i = 0; i < s.designs.size(); ++i) {
    if (retry_failed) {
      const std::string status = recorded_outcome(s, i, out).status;
      if (status == "passed" || status == "failed") continue;
    }
    indices.push_back(i);
  }
  return indices;
}

/// One Slurm task: its designs through the pool with one worker; the submitting study tabulates them.
int run_task(const StudyOptions& o, const study::StudySpec& s) {
  std::string error;
  const std::vector<std::string> ids = task_designs(o.task_list, o.task_index, error);
  if (!error.empty()) {
    std::cerr << "rodforge study: " << error << "\n";
    return kInputError;
  }
  std::vector<size_t> indices;
  for (const std::string& id : ids) {
    const auto it =
        std::find_if(s.designs.begin(), s.designs.end(), [&](const study::Design& d) { return d.id == id; });
    if (it == s.designs.end()) {
      std::cerr << "rodforge study: design '" << id << "' of the task list is not in the study (was the study file "
                << "changed after the submission?)\n";
      return kInputError;
    }
    indices.push_back(static_cast<size_t>(it - s.designs.begin()));
  }
  InterruptHandler interrupt;  // Slurm's scancel and --time send SIGTERM: the design stops at its step
  run_design_pool(s, o.out_dir, indices, 1, interrupt, [&](size_t i, const DesignRun& run) {
    const study::DesignOutcome oc = design_outcome(s, i, design_folder(o.out_dir, s.designs[i]), run);
    std::cout << s.designs[i].id << ": " << (oc.status.empty() ? "not run" : oc.status) << ", "
              << duration_text(run.wall_seconds) << (oc.message.empty() ? "" : ": " + oc.message) << std::endl;
  });
  return interrupt.signal_received() ? 128 + interrupt.signal_received() : kOk;
}

int run_local(const StudyOptions& o, const study::StudySpec& s, const std::vector<size_t>& indices,
              std::vector<study::DesignOutcome>& outcomes, const InterruptHandler& interrupt) {
  const fs::path out(o.out_dir);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const bool terminal = !o.quiet && ::isatty(2);
  size_t done = 0;
  double busy_seconds = 0.0;  // wall time of the designs run, for the estimate of what is left
  Clock::time_point last_table = Clock::now();
  Counts c(outcomes);  // kept up to date as designs end: a recount each time would be quadratic in the designs
  run_design_pool(s, out, indices, jobs, interrupt, [&](size_t i, const DesignRun& run) {
    study::DesignOutcome& oc = outcomes[i];
    c.add(oc, -1);
    oc = design_outcome(s, i, design_folder(out, s.designs[i]), run);
    c.add(oc, 1);
    ++done;
    busy_seconds += run.wall_seconds;
    if (!o.quiet && !terminal && !oc.status.empty())
      std::cerr << s.designs[i].id << ": " << oc.status << (oc.reused ? " (results kept)" : "") << ", "
                << duration_text(run.wall_seconds) << (oc.message.empty() ? "" : ": " + oc.message) << "\n";
    if (terminal) {
      const size_t left = indices.size() - done;
      const double eta = busy_seconds / static_cast<double>(done) * static_cast<double>(left) / jobs;
      std::cerr << "\r\033[K" << done << "/" << indices.size() << " designs: " << c.passed << " passed, " << c.failed
                << " failed, " << c.errors << " could not run"
                << (left ? ", about " + duration_text(eta) + " left" : "") << std::flush;
    }
    if (seconds_since(last_table) > kTableIntervalSeconds) {
      write_tables(s, outcomes, out);
      last_table = Clock::now();
    }
  });
  if (terminal) std::cerr << "\n";
  return kOk;
}

/// The outcome of a design whose Slurm task ended without its worker recording the end (cancelled, killed, its
/// node lost): an error with what Slurm says of the task (`state`, from slurm_task_state) and where its log is.
study::DesignOutcome vanished_task_outcome(const SlurmTask& task, const std::string& state) {
  study::DesignOutcome oc;
  const std::string name = task.job + "_" + std::to_string(task.task);
  oc.status = "error";
  oc.message = "its Slurm task " + name + " ended without recording a result (" +
               (state.empty() ? "Slurm no longer knows it" : state) + "; its log: slurm/" + name +
               ".out); --retry-failed runs it again";
  return oc;
}

int run_slurm(const StudyOptions& o, const study::StudySpec& s, const std::vector<size_t>& indices,
              std::vector<study::DesignOutcome>& outcomes, const InterruptHandler& interrupt) {
  const fs::path out(o.out_dir);
  std::string error;
  const std::optional<std::string> job = submit_design_array(o.study_path, out, s, indices, o.slurm, error);
  if (!job) {
    std::cerr << "rodforge study: " << error << "\n";
    return kOutputError;
  }
  if (!o.quiet)
    std::cerr << "rodforge study: submitted " << indices.size() << " designs as Slurm job array " << *job
              << " (task logs: " << (out / "slurm").string() << "/" << *job << "_TASK.out)\n";
  if (o.no_wait) {
    if (!o.quiet)
      std::cerr << "rodforge study: tabulate them when they have run: rodforge study --collect " << o.out_dir << "\n";
    return -1;  // nothing to tabulate yet
  }
  const bool terminal = !o.quiet && ::isatty(2);
  const auto tick = [&] {
    if (!terminal) return;
    size_t ended = 0;
    for (size_t i : indices) ended += fs::exists(design_folder(out, s.designs[i]) / "run.json") ? 1 : 0;
    std::cerr << "\r\033[K" << ended << "/" << indices.size() << " designs ended (job " << *job << ")" << std::flush;
  };
  if (!wait_for_array(*job, interrupt, tick, error)) {
    std::cerr << (terminal ? "\n" : "") << "rodforge study: " << error << "; the job may still run: rodforge study "
              << "--collect " << o.out_dir << " tabulates what it has\n";
    return kOutputError;
  }
  if (terminal) std::cerr << "\n";
  const std::map<std::string, SlurmTask> sent = submitted_designs(out);
  for (size_t i = 0; i < s.designs.size(); ++i) outcomes[i] = recorded_outcome(s, i, out);
  for (size_t i : indices) {
    if (!outcomes[i].status.empty() || read_design_run(design_folder(out, s.designs[i]))) continue;
    // Sent, and no worker recorded its end: the task vanished (cancelled, killed, its node lost).
    const auto t = sent.find(s.designs[i].id);
    if (t == sent.end() || interrupt.signal_received()) continue;
    outcomes[i] = vanished_task_outcome(t->second, slurm_task_state(t->second));
  }
  return kOk;
}

/// Where a study's folder records its study file, for --collect.
fs::path study_record(const fs::path& out) { return out / "study.txt"; }

}  // namespace

int run_study(const StudyOptions& given) {
  StudyOptions o = given;
  if (!o.collect_dir.empty()) {
    o.out_dir = o.collect_dir;
    std::ifstream record(study_record(o.out_dir));
    if (!std::getline(record, o.study_path)) {
      std::cerr << "rodforge study: '" << o.out_dir << "' holds no study (" << study_record(o.out_dir).string()
                << " is missing): --collect takes the folder of an earlier `rodforge study -o`\n";
      return kInputError;
    }
  }
  DiagnosticSink sink;
  const study::StudySpec s = study::read_study(o.study_path, sink);
  for (const auto& d : sink.diagnostics()) std::cerr << d.format() << "\n";
  if (sink.has_errors()) {
    std::cerr << "rodforge study: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in '"
              << o.study_path << "'; nothing run\n";
    return kInputError;
  }
  if (!o.task_list.empty()) return run_task(o, s);

  std::string error;
  const std::optional<OutputLock> lock = lock_output_folder(o.out_dir, error);
  if (!lock) {
    std::cerr << "rodforge study: " << error << "\n";
    return kOutputError;
  }
  const fs::path out(o.out_dir);
  std::vector<study::DesignOutcome> outcomes(s.designs.size());
  const Clock::time_point start = Clock::now();
  InterruptHandler interrupt;
  try {
    exporter::write_file_atomically(study_record(out), fs::absolute(o.study_path).string() + "\n");
    if (!o.collect_dir.empty()) {
      const std::map<std::string, SlurmTask> sent = submitted_designs(out);
      for (size_t i = 0; i < s.designs.size(); ++i) {
        outcomes[i] = recorded_outcome(s, i, out);
        const auto t = sent.find(s.designs[i].id);
        if (outcomes[i].status.empty() && t != sent.end() && !read_design_run(design_folder(out, s.designs[i]))) {
          const std::string state = slurm_task_state(t->second);
          if (state.rfind("PENDING", 0) == 0 || state.rfind("RUNNING", 0) == 0) continue;  // still to come: not run
          outcomes[i] = vanished_task_outcome(t->second, state);
        }
      }
    } else {
      const std::vector<size_t> indices = designs_to_run(s, out, o.retry_failed);
      for (size_t i = 0; i < s.designs.size(); ++i)  // what is not run again keeps what it has
        if (!std::binary_search(indices.begin(), indices.end(), i)) outcomes[i] = recorded_outcome(s, i, out);
      if (o.retry_failed && !o.quiet)
        std::cerr << "rodforge study: " << indices.size() << " of " << s.designs.size()
                  << " designs have no result or did not run to their end: running them again\n";
      const int rc = o.executor == "slurm" ? run_slurm(o, s, indices, outcomes, interrupt)
                                           : run_local(o, s, indices, outcomes, interrupt);
      if (rc == -1) return kOk;  // submitted, not waited for
      if (rc != kOk) return rc;
    }
    write_tables(s, outcomes, out);
    exporter::write_file_atomically(out / "report.html", study::study_report_html(s, outcomes, out));
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge study: " << e.what() << "\n";
    return kOutputError;
  }
  const bool exported = interrupt.signal_received() || export_kept_designs(o, s, outcomes);
  if (!o.quiet) print_summary(s, outcomes, out, seconds_since(start));
  if (const int sig = interrupt.signal_received()) {
    std::cerr << "rodforge study: interrupted by " << signal_name(sig) << "; the next run of the study takes up "
              << "from here\n";
    return 128 + sig;
  }
  const int rc = Counts(outcomes).exit_code();
  return rc == kOk && !exported ? kOutputError : rc;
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
