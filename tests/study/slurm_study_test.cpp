// tests/study/slurm_study_test.cpp — `rodforge study --executor slurm` on a real Slurm cluster that each test
// starts on this machine (Debian's slurmctld, slurmd and munged, loopback only, everything under a temporary
// folder: tests/study/slurm_cluster.sh) and shuts down however the test ends: the sample studies give the
// local executor's tables, a task that vanishes is reported and --retry-failed runs only it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/study/swinging_finger.hpp"
#include "tests/test_utils/background.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kCluster = "bash " + rf::test::source_path("tests/study/slurm_cluster.sh").string();

/// A Slurm cluster for the life of one test; SLURM_CONF points the test's commands (and rodforge) at it.
class SlurmCluster {
 public:
  explicit SlurmCluster(const fs::path& dir) : dir_(dir) {
    const auto r = rf::test::run_command(kCluster + " start " + dir.string(), false);
    const std::string prefix = "export SLURM_CONF=";
    const size_t at = r.output.rfind(prefix);
    if (r.exit_code == 0 && at != std::string::npos) {
      std::string conf = r.output.substr(at + prefix.size());
      conf.erase(conf.find_last_not_of("\n") + 1);
      ::setenv("SLURM_CONF", conf.c_str(), 1);
      up_ = true;
    }
  }
  ~SlurmCluster() {
    rf::test::run_command(kCluster + " stop " + dir_.string());
    ::unsetenv("SLURM_CONF");
  }
  bool up() const { return up_; }
  std::string log() const {
    return rf::test::read_text(dir_ / "log" / "slurmctld.log") + rf::test::read_text(dir_ / "log" / "slurmd.log");
  }

 private:
  fs::path dir_;
  bool up_ = false;
};

#define REQUIRE_SLURM()                                                       \
  REQUIRE_TOOL(rf::test::run_command(kCluster + " available").exit_code == 0, \
               "Slurm (slurmctld, slurmd, slurm-client, munge; scripts/setup.sh installs them)")

/// A table with the wall times (and their junit time attributes) taken out: what both executors must agree on.
std::string without_wall_times(const std::string& text) {
  std::string t = std::regex_replace(text, std::regex(",(passed|failed|error|timeout),[0-9.e+-]+,"), ",$1,T,");
  return std::regex_replace(t, std::regex(" time=\"[0-9.e+-]+\""), " time=\"T\"");
}

/// A short folder for the cluster: munged's socket path must stay under the kernel's 108 bytes.
fs::path cluster_dir(const std::string& name) {
  const fs::path d = fs::path("/tmp") / ("rfslurm_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(SlurmStudy, TheSampleStudiesGiveTheLocalTablesOnARealCluster) {
  REQUIRE_SLURM();
  SlurmCluster cluster(cluster_dir("samples"));
  ASSERT_TRUE(cluster.up()) << "the Slurm cluster did not start";
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_slurm_study_test", "samples");
  for (const std::string name : {"soft_finger_study", "arm_study"}) {
    const std::string study = rf::test::source_path("samples/studies/" + name + ".yaml").string();
    const fs::path local = dir / (name + "_local"), slurm = dir / (name + "_slurm");
    const auto l = rf::test::run_rodforge("study " + study + " -o " + local.string() + " -j 2");
    const auto s = rf::test::run_rodforge("study " + study + " -o " + slurm.string() + " --executor slurm");
    EXPECT_EQ(s.exit_code, l.exit_code) << s.output << "\n" << cluster.log();
    EXPECT_THAT(s.output, HasSubstr("as Slurm job array"));
    const std::string table = rf::test::read_text(slurm / "results.csv");
    EXPECT_EQ(without_wall_times(table), without_wall_times(rf::test::read_text(local / "results.csv"))) << name;
    EXPECT_EQ(without_wall_times(rf::test::read_text(slurm / "junit.xml")),
              without_wall_times(rf::test::read_text(local / "junit.xml")))
        << name;
    EXPECT_THAT(table, Not(HasSubstr(",error,"))) << table;
    EXPECT_THAT(table, HasSubstr(",passed,")) << table;
  }
}

// The swinging finger with three designs, the second lasting `second_duration` seconds.
void write_study(const fs::path& dir, const std::string& second_duration) {
  rf::test::write_swinging_finger(dir);
  std::ofstream(dir / "study.yaml") << "base: swing.yaml\ndesigns:\n  table: [{duration: 0.01}, {duration: "
                                    << second_duration << "}, {duration: 0.02}]\ncriteria:\n"
                                    << "  - {name: tip, point: finger.end, quantity: uz, of: min}\n";
}

TEST(SlurmStudy, ATaskThatVanishesIsReportedAndRetriedAlone) {
  REQUIRE_SLURM();
  SlurmCluster cluster(cluster_dir("vanish"));
  ASSERT_TRUE(cluster.up()) << "the Slurm cluster did not start";
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_slurm_study_test", "vanish");
  write_study(dir, "1.0e5");  // d002 runs until it is killed
  const fs::path out = dir / "out";
  const auto submitted = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + out.string() +
                                                " --executor slurm --no-wait");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  EXPECT_THAT(submitted.output, HasSubstr("rodforge study --collect " + out.string()));
  const std::string submissions = rf::test::read_text(out / "slurm" / "submissions.tsv");
  const std::string job = submissions.substr(0, submissions.find('\t'));
  ASSERT_FALSE(job.empty());
  // While d002 runs, the others end; a collect then shows d002 as still to come, not as an error.
  ASSERT_TRUE(rf::test::eventually([&] {
    return fs::exists(out / "designs" / "d001" / "run.json") && fs::exists(out / "designs" / "d003" / "run.json") &&
           fs::exists(out / "designs" / "d002" / "model" / "model.yaml");
  })) << cluster.log();
  const auto early = rf::test::run_rodforge("study --collect " + out.string());
  EXPECT_EQ(early.exit_code, 3) << early.output;  // not every design has run
  EXPECT_THAT(rf::test::read_text(out / "results.csv"), HasSubstr("d002,1e+05,,,,not_run,"));
  // The node dies under d002's task: SIGKILL to its processes (the task's rodforge and the design's), which
  // then record nothing; Slurm sees the task fail.
  // Only this test's processes: another study (another test) may run on another cluster beside it.
  rf::test::run_command("pkill -KILL -f -- '--task-list " + (out / "slurm" / "array_1.txt").string() +
                        " --task-index 1$'; pkill -KILL -f -- '-o " + (out / "designs" / "d002").string() + " '");
  ASSERT_TRUE(rf::test::eventually([&] {
    return rf::test::run_command("squeue -h -j " + job).output.find_first_not_of(" \n") == std::string::npos;
  }));
  const auto collected = rf::test::run_rodforge("study --collect " + out.string());
  EXPECT_EQ(collected.exit_code, 3) << collected.output;
  const std::string table = rf::test::read_text(out / "results.csv");
  EXPECT_THAT(table, HasSubstr("d002,1e+05,,,,error,"));
  EXPECT_THAT(table, HasSubstr("its Slurm task " + job + "_1 ended without recording a result"));
  EXPECT_THAT(table, HasSubstr("d001,0.01,"));

  write_study(dir, "0.03");  // the design fixed; --retry-failed runs it, and only it
  const auto retried = rf::test::run_rodforge("study " + (dir / "study.yaml").string() + " -o " + out.string() +
                                              " --executor slurm --retry-failed");
  EXPECT_EQ(retried.exit_code, 0) << retried.output << cluster.log();
  EXPECT_THAT(retried.output, HasSubstr("1 of 3 designs have no result"));
  EXPECT_THAT(retried.output, HasSubstr("submitted 1 designs as Slurm job array"));
  EXPECT_THAT(rf::test::read_text(out / "results.csv"), HasSubstr("d002,0.03,"));
  EXPECT_THAT(rf::test::read_text(out / "results.csv"), Not(HasSubstr(",error,")));
}

TEST(SlurmStudy, WithoutSbatchTheMessageSaysWhatToInstall) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_slurm_study_test", "no_sbatch");
  write_study(dir, "0.05");
  const auto r =
      rf::test::run_command("env PATH=/nonexistent " + rf::test::rodforge_exe() + " study " +
                            (dir / "study.yaml").string() + " -o " + (dir / "out").string() + " --executor slurm");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--executor slurm needs Slurm's sbatch, which is not on PATH (Debian: apt-get "
                                  "install slurm-client)"));
}

}  // namespace
