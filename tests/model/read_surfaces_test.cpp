// tests/model/read_surfaces_test.cpp — the model file's surfaces: CAD meshes bound to a beam, to the beams of
// a branched soft part, to a rigid body or to the ground; mesh paths are relative to the model file.
// The YAML texts start with a newline, so their first line is line 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "model/spec.hpp"
#include "tests/model/read_spec_test_util.hpp"
#include "tests/test_utils/process.hpp"

namespace rf::model {
namespace {

using namespace read_spec_testing;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

constexpr char kTwoItems[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - {name: hub, mass: 1, inertia: [1, 1, 1], position: [0, 0, 0]}
surfaces:
)";

// Writes `yaml` as DIR/model.yaml next to an (empty) DIR/parts/arm.stl and loads it from there.
Loaded load_in_dir(const std::string& yaml, std::string* path_out = nullptr) {
  const auto dir = rf::test::fresh_temp_dir("rodforge_read_spec_test", "surfaces");
  std::filesystem::create_directories(dir / "parts");
  std::ofstream(dir / "parts" / "arm.stl") << "solid x\nendsolid x\n";
  const auto path = (dir / "model.yaml").string();
  std::ofstream(path) << yaml;
  if (path_out) *path_out = path;
  Loaded l;
  l.spec = read_spec(path, l.sink);
  return l;
}

TEST(LoadSpecSurfaces, ReadsBeamAndBodySurfaces) {
  const Loaded l = load_in_dir(std::string(kTwoItems) +
                               "  - {name: arm_skin, mesh: parts/arm.stl, beam: arm}\n"
                               "  - {name: hub_shell, mesh: parts/arm.stl, body: hub}\n"
                               "  - {name: base, mesh: parts/arm.stl, body: ground}\n");
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  ASSERT_EQ(l.spec.surfaces.size(), 3u);
  EXPECT_EQ(l.spec.surfaces[0].name, "arm_skin");
  EXPECT_EQ(l.spec.surfaces[0].mesh, "parts/arm.stl");
  EXPECT_EQ(l.spec.surfaces[0].beam, "arm");
  EXPECT_EQ(l.spec.surfaces[0].body, "");
  EXPECT_EQ(l.spec.surfaces[1].body, "hub");
  EXPECT_EQ(l.spec.surfaces[1].mesh_src.line, 12);
  EXPECT_FALSE(l.spec.surfaces[1].on_ground());
  EXPECT_TRUE(l.spec.surfaces[2].on_ground());  // a static part, as in joints' 'a: ground'
}

TEST(LoadSpecSurfaces, ReportsEachProblemAtItsPlace) {
  std::string path;
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm, colour: red}\n", &path);
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), MatchesRegex(".*model.yaml:11:47: error: surfaces\\[0\\] 's': unknown key 'colour'.*"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm, body: hub}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:47: error: surfaces[0] 's': 'body' is not allowed together with 'beam'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:5: error: surfaces[0] 's': missing required key 'beam', 'beams' or 'body'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/nothere.stl, beam: arm}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:21: error: surfaces[0] 's': mesh: cannot read '"));
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("parts/nothere.stl'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: amr}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:42: error: surfaces[0] 's': unknown beam 'amr' (did you mean 'arm'?)"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: hub}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("'hub' is a rigid body, not a beam (write 'body: hub')"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm}\n"
                                                          "  - {name: t, mesh: parts/arm.stl, beam: arm}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":12:42: error: surfaces[1] 't': beam 'arm' already carries surfaces[0]"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  name: s\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces: expected a list"));
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// A branched soft part's surface on all its beams (`beams:`): each name checked at its own place.
TEST(LoadSpecSurfaces, BranchedPartOnSeveralBeams) {
  const std::string three = std::string(kTwoItems).substr(0, std::string(kTwoItems).find("rigid_bodies:")) +
                            "  - {name: arm_2, start: [1, 0, 0], end: [2, 0, 0], elements: 2, section: {EA: 1, GA2: 1, "
                            "GA3: 1, GJ: 1, EI2: 1, EI3: 1}}\n"
                            "rigid_bodies:\n  - {name: hub, mass: 1, inertia: [1, 1, 1], position: [0, 0, 0]}\n"
                            "surfaces:\n";
  std::string path;
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm_2]}\n", &path);
    ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
    ASSERT_EQ(l.spec.surfaces.size(), 1u);
    EXPECT_EQ(l.spec.surfaces[0].beams, (std::vector<std::string>{"arm", "arm_2"}));
    EXPECT_TRUE(l.spec.surfaces[0].beam.empty());
    EXPECT_FALSE(l.spec.surfaces[0].on_ground());
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, amr_2]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(),
                HasSubstr(":12:49: error: surfaces[0] 'y': unknown beam 'amr_2' (did you mean 'arm_2'?); known: arm, arm_2"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: []}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(),
                HasSubstr(":12:43: error: surfaces[0] 'y': beams: expected a non-empty list of beam names"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beam: arm, beams: [arm_2]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces[0] 'y': 'beams' is not allowed together with 'beam'"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, hub]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("'hub' is a rigid body, not a beam (write 'body: hub')"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("beams[1]: beam 'arm' is listed twice"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm_2]}\n"
                                         "  - {name: z, mesh: parts/arm.stl, beam: arm_2}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces[1] 'z': beam 'arm_2' already carries surfaces[0]"));
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

}  // namespace
}  // namespace rf::model
