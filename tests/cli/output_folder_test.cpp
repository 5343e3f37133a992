// tests/cli/output_folder_test.cpp — the output folder of a run (cli/output_folder.hpp, cli/interrupt.hpp),
// with real rodforge processes: a second run into a folder in use is refused and names the first; SIGINT
// and SIGTERM stop a run at the end of a step with its files finished and summary.json saying so; a new run
// clears an earlier one's results and the temporaries that ended processes left; the output size announced before
// a long run is what it writes.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_utils/background.hpp"
#include "tests/test_utils/paths.hpp"
#include "tests/test_utils/process.hpp"

namespace {

namespace fs = std::filesystem;
using rf::test::Background;
using rf::test::eventually;
using ::testing::HasSubstr;

// A soft cantilever swinging under gravity for far longer than any test waits: only a signal ends it.
constexpr char kEndless[] = R"(title: "Cantilever swinging until interrupted"
beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 20
    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0,
              mass_per_length: 0.1, rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
supports:
  - {point: rod.start, type: clamp}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
analysis:
  type: dynamic
  duration: 1.0e5
  step: 1.0e-3
  output_interval: 0.02
  adaptive: false
)";

// Whether another process holds the folder's lock (as the kernel says, not the file's contents).
bool locked_by_another(const fs::path& out) {
  const int fd = ::open((out / ".rodforge.lock").c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // releases it again when it was free
  return !free;
}

std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path());
  return found;
}

nlohmann::json read_json(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in, nullptr, false);
}

class Interrupted : public ::testing::TestWithParam<int> {};

TEST_P(Interrupted, RunStopsAtAStepWithItsFilesFinishedAndTheFolderLockedUntilThen) {
  const int sig = GetParam();
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_output_folder_test", sig == SIGINT ? "int" : "term");
  std::ofstream(dir / "endless.yaml") << kEndless;
  const fs::path out = dir / "out";
  // (5,000,001 frames: past the frame limit of docs/limits.md, which --allow-large lifts)
  Background first({"solve", (dir / "endless.yaml").string(), "-o", out.string(), "-q", "--allow-large"},
                   dir / "first.log");
  ASSERT_GT(first.pid(), 0);
  ASSERT_TRUE(eventually([&] { return fs::exists(out / "vtk" / "beams_000002.vtu") || !first.running(); }));
  ASSERT_TRUE(first.running()) << rf::test::read_text(dir / "first.log");
  ASSERT_TRUE(locked_by_another(out));

  // A second run into the same folder is refused, naming the first; it writes nothing there.
  const rf::test::ProcessResult second =
      rf::test::run_rodforge("solve " + (dir / "endless.yaml").string() + " -o " + out.string() + " --allow-large");
  EXPECT_EQ(second.exit_code, 3) << second.output;
  EXPECT_THAT(second.output, HasSubstr("the output folder '" + out.string() +
                                       "' is being written by another rodforge (process " +
                                       std::to_string(first.pid()) + ": "));
  EXPECT_THAT(second.output, HasSubstr("wait for it to end, or choose another output folder"));

  ASSERT_EQ(::kill(first.pid(), sig), 0);
  EXPECT_EQ(first.wait(), 128 + sig);
  std::ifstream log(dir / "first.log");
  const std::string printed((std::istreambuf_iterator<char>(log)), {});
  EXPECT_THAT(printed, HasSubstr(sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"));

  const nlohmann::json summary = read_json(out / "summary.json");
  ASSERT_FALSE(summary.is_discarded());
  EXPECT_EQ(summary["status"], "interrupted");
  const double reached = summary["load_factor"];  // dynamics: the time reached [s]
  EXPECT_GT(reached, 0.04);
  EXPECT_THAT(summary["message"].get<std::string>(), HasSubstr("interrupted at t = "));
  EXPECT_TRUE(temporaries(out).empty());
  // The tables end at the last stored frame before the stop, whole; the series lists every frame written.
  const auto nodes = rf::test::read_csv(out / "tables" / "nodes.csv");
  ASSERT_FALSE(nodes.empty());
  EXPECT_LE(std::stod(nodes.back().at("time")), reached + 1e-12);
  const int frames = std::stoi(nodes.back().at("step")) + 1;
  EXPECT_EQ(static_cast<int>(nodes.size()), frames * 21);  // 21 nodes per stored frame
  EXPECT_EQ(rf::test::read_csv(out / "tables" / "energy.csv").size(), static_cast<size_t>(frames));
  std::ifstream pvd(out / "beams.pvd");
  const std::string series((std::istreambuf_iterator<char>(pvd)), {});
  EXPECT_THAT(series, HasSubstr("beams_" + std::string(6 - std::to_string(frames - 1).size(), '0') +
                                std::to_string(frames - 1) + ".vtu"));
  EXPECT_FALSE(locked_by_another(out));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return info.param == SIGINT ? "SIGINT" : "SIGTERM"; });

// The pid of a process that has ended (spawned, reaped): no process has it until the kernel reuses it.
pid_t ended_process() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(OutputFolder, ANewRunClearsTheEarlierResultsAndTheTemporariesOfEndedProcesses) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_output_folder_test", "rerun");
  const fs::path out = dir / "out";
  fs::create_directories(out / "tables");
  fs::create_directories(out / "vtk");
  std::ofstream(out / "summary.json") << R"({"status": "converged", "model": {"file": "older.yaml"}})";
  std::ofstream(out / "tables" / "older.csv") << "a,b\n1,2\n";
  std::ofstream(out / "vtk" / "beams_000999.vtu") << "<VTKFile/>\n";
  const fs::path dead = out / ("animation.glb.tmp." + std::to_string(ended_process()));
  const fs::path alive = out / ("notes.txt.tmp." + std::to_string(::getpid()));  // this test runs
  std::ofstream(dead) << "left by a killed run";
  std::ofstream(alive) << "still being written";
  std::ofstream(out / "notes.txt") << "the user's own file";

  const fs::path model = rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml");
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + model.string() + " -o " + out.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_json(out / "summary.json")["model"]["file"], model.string());
  EXPECT_FALSE(fs::exists(out / "tables" / "older.csv"));
  EXPECT_FALSE(fs::exists(out / "vtk" / "beams_000999.vtu"));
  EXPECT_TRUE(fs::exists(out / "tables" / "nodes.csv"));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  fs::remove_all(dir);
}

// A folder of the user's that rodforge never wrote (no summary.json, no lock file) keeps a tables/ of its own.
TEST(OutputFolder, AFolderRodforgeNeverWroteIntoKeepsItsFiles) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_output_folder_test", "users");
  fs::create_directories(dir / "tables");
  std::ofstream(dir / "tables" / "measured.csv") << "t,x\n0,0\n";
  const fs::path model = rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml");
  const rf::test::ProcessResult r = rf::test::run_rodforge("solve " + model.string() + " -o " + dir.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "tables" / "measured.csv"));
  EXPECT_TRUE(fs::exists(dir / "tables" / "nodes.csv"));
  fs::remove_all(dir);
}

// The size in "about 2.3 MB of output", in bytes.
double announced_output_bytes(const std::string& output) {
  const std::string key = "frames, about ";
  const size_t at = output.find(key);
  if (at == std::string::npos) return -1.0;
  std::istringstream in(output.substr(at + key.size()));
  double value = 0.0;
  std::string unit;
  in >> value >> unit;
  const std::vector<std::string> units = {"bytes", "kB", "MB", "GB"};
  for (size_t u = 0; u < units.size(); ++u)
    if (unit == units[u]) return value * std::pow(1000.0, static_cast<double>(u));
  return -1.0;
}

TEST(OutputFolder, TheAnnouncedOutputSizeOfARigidBodyRunIsWhatItWrites) {
  // The PID pendulum (one body, joint, point and controller; 2001 frames) writes its tables, plots and report, no
  // beam elements: the estimate counts their rows.
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_output_folder_test", "size");
  const rf::test::ProcessResult r =
      rf::test::run_rodforge("solve " + (rf::test::source_dir() / "samples/controllers/pendulum_pid.yaml").string() +
                             " -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double announced = announced_output_bytes(r.output);
  ASSERT_GT(announced, 0.0) << r.output;
  double written = 0.0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "out"))
    if (entry.is_regular_file()) written += static_cast<double>(entry.file_size());
  EXPECT_NEAR(announced / written, 1.0, 0.2) << "announced " << announced << " bytes, wrote " << written;
  fs::remove_all(dir);
}

}  // namespace
