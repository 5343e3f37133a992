// cli/slurm_executor.cpp — sbatch, squeue, scancel and scontrol run as child processes (no shell: paths are
// passed as they are), and the files under DIR/slurm/ that record what was submitted:
//   array_N.txt      the designs of one submission: "designs_per_task M", then one design id per line
//   array_N.sh       its batch script
//   submissions.tsv  one line per submission: job id, tab, array_N.txt
//   JOB_TASK.out     each task's output
#include "cli/slurm_executor.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/design_pool.hpp"
#include "exporter/atomic_file.hpp"

namespace rf::cli {

namespace fs = std::filesystem;

namespace {

/// Slurm's default MaxArraySize is 1001: an array of at most 1000 tasks is accepted everywhere.
constexpr size_t kMaxTasks = 1000;

struct Captured {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `args` (args[0] found on PATH) and captures what it prints.
Captured capture(const std::vector<std::string>& args) {
  Captured c;
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return c;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipe_fds[0]);
    ::dup2(pipe_fds[1], 1);
    ::dup2(pipe_fds[1], 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  if (pid < 0) {
    ::close(pipe_fds[0]);
    return c;
  }
  char buf[4096];
  ssize_t n;
  while ((n = ::read(pipe_fds[0], buf, sizeof buf)) > 0) c.output.append(buf, static_cast<size_t>(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

/// `text` quoted for sh: in single quotes, each ' written as '\''.
std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

std::optional<std::string> submit_design_array(const std::string& study_path, const fs::path& out,
                                               const study::StudySpec& s, const std::vector<size_t>& indices,
                                               const SlurmOptions& o, std::string& error) {
  const std::string sbatch = find_on_path("sbatch");
  if (sbatch.empty()) {
    error =
        "--executor slurm needs Slurm's sbatch, which is not on PATH (Debian: apt-get install slurm-client); "
        "without --executor the designs run on this machine";
    return std::nullopt;
  }
  const fs::path slurm_dir = out / "slurm";
  exporter::ensure_directory(slurm_dir);
  int n = 1;
  while (fs::exists(slurm_dir / ("array_" + std::to_string(n) + ".txt"))) ++n;
  const fs::path list = slurm_dir / ("array_" + std::to_string(n) + ".txt");
  const fs::path script = slurm_dir / ("array_" + std::to_string(n) + ".sh");
  const size_t per_task = (indices.size() + kMaxTasks - 1) / kMaxTasks;
  const size_t tasks = (indices.size() + per_task - 1) / per_task;
  std::ostringstream ids;
  ids << "designs_per_task " << per_task << "\n";
  std::error_code ec;
  for (size_t i : indices) {
    ids << s.designs[i].id << "\n";
    fs::remove(out / "designs" / s.designs[i].id / "run.json", ec);
  }
  exporter::write_file_atomically(list, ids.str());
  const fs::path absolute_study = fs::absolute(study_path);
  exporter::write_file_atomically(
      script, "#!/bin/sh\n# rodforge study: task $SLURM_ARRAY_TASK_ID of the designs in " + list.filename().string() +
                  "\nexec " + shell_quoted(rodforge_executable()) + " study " + shell_quoted(absolute_study.string()) +
                  " -o " + shell_quoted(fs::absolute(out).string()) + " --task-list " +
                  shell_quoted(fs::absolute(list).string()) + " --task-index \"$SLURM_ARRAY_TASK_ID\"\n");
  std::vector<std::string> args{
      sbatch,
      "--parsable",
      "--job-name=rodforge-study",
      "--array=0-" + std::to_string(tasks - 1) + (o.array_throttle > 0 ? "%" + std::to_string(o.array_throttle) : ""),
      "--output=" + (fs::absolute(slurm_dir) / "%A_%a.out").string(),
      "--chdir=" + fs::absolute(out).string()};
  if (!o.partition.empty()) args.push_back("--partition=" + o.partition);
  if (!o.time.empty()) args.push_back("--time=" + o.time);
  args.push_back(fs::absolute(script).string());
  const Captured c = capture(args);
  const std::string reply = trimmed(c.output);
  // --parsable: "JOBID" or "JOBID;CLUSTER"
  const std::string job = reply.substr(0, reply.find(';'));
  if (c.exit_code != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    error = "sbatch refused the designs' job array: " +
            (reply.empty() ? "exit code " + std::to_string(c.exit_code) : reply);
    return std::nullopt;
  }
  std::ofstream(slurm_dir / "submissions.tsv", std::ios::app) << job << "\t" << list.filename().string() << "\n";
  return job;
}

bool wait_for_array(const std::string& job, const InterruptHandler& interrupt, const std::function<void()>& tick,
                    std::string& error) {
  bool cancelled = false;
  while (true) {
    if (!cancelled && interrupt.signal_received()) {
      capture({"scancel", job});
      cancelled = true;
    }
    const Captured q = capture({"squeue", "-h", "-j", job, "-o", "%i %T"});
    const std::string listed = trimmed(q.output);
    // A job that has left the queue (or that Slurm no longer knows: "Invalid job id") is done.
    if (q.exit_code == 0 && listed.empty()) return true;
    if (q.exit_code != 0) {
      if (listed.find("Invalid job id") != std::string::npos) return true;
      error = "squeue failed: " + (listed.empty() ? "exit code " + std::to_string(q.exit_code) : listed);
      return false;
    }
    tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

std::map<std::string, SlurmTask> submitted_designs(const fs::path& out) {
  std::map<std::string, SlurmTask> sent;
  std::ifstream submissions(out / "slurm" / "submissions.tsv");
  std::string line;
  while (std::getline(submissions, line)) {
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const std::string job = line.substr(0, tab);
    std::ifstream list(out / "slurm" / line.substr(tab + 1));
    std::string word;
    size_t per_task = 1;
    if (!(list >> word >> per_task) || word != "designs_per_task" || per_task == 0) continue;
    std::string id;
    for (size_t k = 0; list >> id; ++k) sent[id] = SlurmTask{job, static_cast<int>(k / per_task)};
  }
  return sent;
}

std::string slurm_task_state(const SlurmTask& t) {
  const Captured c = capture({"scontrol", "show", "job", "-o", t.job + "_" + std::to_string(t.task)});
  if (c.exit_code != 0) return "";
  const auto field = [&](const std::string& key) {
    const size_t at = c.output.find(" " + key + "=");
    if (at == std::string::npos) return std::string();
    const size_t from = at + key.size() + 2;
    return c.output.substr(from, c.output.find(' ', from) - from);
  };
  const std::string state = field("JobState");
  if (state.empty()) return "";
  return state + ", " + field("Reason") + ", exit code " + field("ExitCode");
}

std::vector<std::string> task_designs(const fs::path& list_file, int index, std::string& error) {
  std::ifstream list(list_file);
  std::string word;
  size_t per_task = 0;
  if (!(list >> word >> per_task) || word != "designs_per_task" || per_task == 0) {
    error = "cannot read the task list '" + list_file.string() + "'";
    return {};
  }
  std::vector<std::string> ids;
  std::string id;
  for (size_t k = 0; list >> id; ++k)
    if (index >= 0 && k / per_task == static_cast<size_t>(index)) ids.push_back(id);
  if (ids.empty()) error = "task " + std::to_string(index) + " has no designs in '" + list_file.string() + "'";
  return ids;
}

}  // namespace rf::cli
