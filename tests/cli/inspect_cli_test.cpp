// tests/cli/inspect_cli_test.cpp — `rodforge inspect` end to end: text and JSON output, exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "importer/primitive_meshes.hpp"
#include "tests/importer/importer_test_utils.hpp"
#include "tests/test_utils/obj_text.hpp"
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

// Two bars apart in one part: counted as separate bodies, which a soft part turns into beams of their own.
TEST(InspectCli, SeparateBodiesOfAPartAreCounted) {
  const auto dir = rf::importer::test::temp_dir("cli_bodies");
  rf::importer::TriMesh bars = rf::importer::make_box(rf::Vec3(0.2, 0.01, 0.01));
  bars.V.conservativeResize(16, 3);
  bars.F.conservativeResize(24, 3);
  bars.V.bottomRows(8) = bars.V.topRows(8).rowwise() + rf::Vec3(0, 0.03, 0).transpose();
  bars.F.bottomRows(12) = bars.F.topRows(12).array() + 8;
  const auto f = rf::importer::test::write_file(dir, "bars.obj", rf::test::obj_text({{"bars", bars}}));
  const Result r = run_inspect("inspect " + f.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("2 shells (closed), 0 holes, 0 non-manifold edges; 2 separate bodies (shells that do "
                               "not touch: as a soft part, 2 beams)"));
  const auto j = nlohmann::json::parse(run_inspect("inspect --json " + f.string(), false).out);
  EXPECT_EQ(j["parts"][0]["repair"]["separate_bodies"].get<int>(), 2);
  // The gripper's parts are one body each.
  const auto g = nlohmann::json::parse(run_inspect("inspect --json " + kImportSamples + "gripper.glb", false).out);
  for (const auto& p : g["parts"]) EXPECT_EQ(p["repair"]["separate_bodies"].get<int>(), 1) << p["name"];
}

}  // namespace
