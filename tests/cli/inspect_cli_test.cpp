// tests/cli/inspect_cli_test.cpp — `rodforge inspect` end to end: text and JSON output, exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/importer/importer_test_utils.hpp"
#include "tests/test_utils/process.hpp"

namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

struct Result {
  int exit_code = -1;
  std::string out;
};

Result run_inspect(const std::string& args, bool with_stderr = true) {
  const rf::test::ProcessResult p = rf::test::run_rodforge(args, with_stderr);
  return {p.exit_code, p.output};
}

const std::string kImportSamples = rf::test::source_path("samples/import/").string();

TEST(InspectCli, PrintsPartsFramesRepairAndMass) {
  const Result r = run_inspect("inspect " + kImportSamples + "gripper.glb");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("4 parts"));
  EXPECT_THAT(r.out, ContainsRegex("part '.*finger_l'"));
  EXPECT_THAT(r.out, HasSubstr("repair: welded"));
  EXPECT_THAT(r.out, ContainsRegex("mass [0-9.e-]+ kg"));
}

TEST(InspectCli, JsonIsMachineReadable) {
  const Result r = run_inspect("inspect --json --density 1100 " + kImportSamples + "gripper.glb", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parts"].size(), 4u);
  for (const auto& p : j["parts"]) {
    EXPECT_TRUE(p["repair"]["closed"].get<bool>()) << p["name"];
    EXPECT_GT(p["mass_properties"]["mass"].get<double>(), 0.0);
    EXPECT_EQ(p["mass_properties"]["I_com_W"].size(), 3u);
  }
  EXPECT_EQ(j["errors"].get<int>(), 0);
}

// A density, shell thickness or deflection that is not a positive number would print a meaningless mass: refused
// with the flag named and exit 2, before anything is read.
TEST(InspectCli, NonPositiveDensityThicknessOrDeflectionIsRefused) {
  for (const std::string flag : {"--density -5", "--density 0", "--density nan", "--thickness -1e-3", "--deflection 0"}) {
    const Result r = run_inspect("inspect " + flag + " " + kImportSamples + "gripper.glb");
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr("error: " + flag.substr(0, flag.find(' ')))) << r.out;
    EXPECT_THAT(r.out, HasSubstr("must be a positive number")) << r.out;
    EXPECT_THAT(r.out, Not(HasSubstr("mass "))) << r.out;
  }
  const Result given = run_inspect("inspect --open-part given " + kImportSamples + "gripper.glb");
  EXPECT_EQ(given.exit_code, 2) << given.out;
  EXPECT_THAT(given.out, HasSubstr("--open-part given needs --mass"));
}

TEST(InspectCli, BadInputExitsWithTwoAndNamesTheFile) {
  const auto dir = rf::importer::test::temp_dir("cli");
  const auto f = rf::importer::test::write_file(dir, "empty.stl", "");
  const Result r = run_inspect("inspect " + f.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("empty.stl: error: the file is empty"));
  const Result u = run_inspect("inspect --unit furlong " + f.string());
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_THAT(u.out, HasSubstr("--unit 'furlong'"));
}

}  // namespace
