// cli/design_outcome.cpp — a design's outcome from its run facts and its files (summary.json, tables/, log.txt).
#include "cli/design_outcome.hpp"

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/json_file.hpp"
#include "cli/run_solve.hpp"
#include "common/format_number.hpp"
#include "exporter/atomic_file.hpp"

namespace rf::cli {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The first error line of a design's log, else its last line.
std::string log_message(const std::string& log) {
  std::istringstream in(log);
  std::string line, last, first_error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (first_error.empty() && line.find("error") != std::string::npos) first_error = line;
  }
  return first_error.empty() ? last : first_error;
}

}  // namespace

void write_design_run(const fs::path& dir, const DesignRun& run) {
  const nlohmann::json j = {{"exit_code", run.exit_code},
                            {"signal", run.signal},
                            {"timed_out", run.timed_out},
                            {"interrupted", run.interrupted},
                            {"wall_seconds", run.wall_seconds}};
  exporter::write_file_atomically(dir / "run.json", j.dump(2) + "\n");
}

std::optional<DesignRun> read_design_run(const fs::path& dir) {
  const nlohmann::json j = read_json_file(dir / "run.json");
  if (!j.is_object()) return std::nullopt;
  try {
    DesignRun run;
    run.exit_code = j.at("exit_code").get<int>();
    run.signal = j.at("signal").get<int>();
    run.timed_out = j.at("timed_out").get<bool>();
    run.interrupted = j.at("interrupted").get<bool>();
    run.wall_seconds = j.at("wall_seconds").get<double>();
    return run;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

study::DesignOutcome design_outcome(const study::StudySpec& s, size_t index, const fs::path& dir,
                                    const DesignRun& run) {
  study::DesignOutcome out;
  out.wall_seconds = run.wall_seconds;
  const nlohmann::json summary = read_json_file(dir / "summary.json");
  if (summary.is_object() && summary.contains("model") && summary["model"].is_object())
    out.model_hash = summary["model"].value("hash", "");
  const std::string summary_message = summary.is_object() ? summary.value("message", "") : std::string();
  if (run.timed_out) {
    out.status = "timeout";
    out.message = "stopped after " + format_significant(s.timeout_seconds, 4) + " s (timeout)" +
                  (summary_message.empty() ? "" : "; " + summary_message);
    return out;
  }
  if (run.interrupted) return out;  // stopped by the study's interruption: not run
  const std::string log = read_text(dir / "log.txt");
  out.reused = log.find("results of the same model kept") != std::string::npos;
  if (run.exit_code == kOk || run.exit_code == kSolveFailed) {
    out.evaluation = study::evaluate_criteria(s, s.designs.at(index), dir);
    if (run.exit_code == kSolveFailed) {
      out.status = "error";
      out.message = "the solve did not converge: " + (summary_message.empty() ? "(no summary)" : summary_message);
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
  if (run.signal)
    out.message =
        "the design's process was killed by signal " + std::to_string(run.signal) + " (" + strsignal(run.signal) + ")";
  else
    out.message = log_message(log);
  if (out.message.empty()) out.message = "exit code " + std::to_string(run.exit_code);
  return out;
}

}  // namespace rf::cli
