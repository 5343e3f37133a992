// tests/tagging/place_supports_test.cpp — supports placed on hand-made items: stations in a box, a soft part's
// end, a prescribed motion, and the messages of supports that cannot be placed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tagging/place_supports.hpp"
#include "tests/tagging/pass_fixtures.hpp"

namespace {

using Kind = rf::tagging::SupportPlacement::Kind;

TEST(PlaceSupports, BoxesEndsAndMotionsBecomeModelPoints) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node supports = YAML::Load(
      "- {part: rod, inside_box: {min: [-0.05, -1, -1], max: [0.25, 1, 1]}, type: pin}\n"
      "- {point: rod.end}\n"
      "- {part: rod, end: end, motion: {type: ramp, end: 1}, axis: [0, 0, 1]}\n");
  const auto placed = rf::tagging::place_supports(supports, y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(placed.size(), 3u);
  EXPECT_EQ(placed[0].kind, Kind::Held);
  EXPECT_THAT(placed[0].points, ::testing::ElementsAre("rod.0", "rod.1", "rod.2"));  // stations at 0, 0.1, 0.2
  EXPECT_EQ(placed[1].kind, Kind::AsWritten);
  EXPECT_EQ(placed[2].kind, Kind::Moved);
  EXPECT_THAT(placed[2].points, ::testing::ElementsAre("rod.end"));
  EXPECT_EQ(placed[2].along, "translation");
  EXPECT_EQ(rf::tagging::motion_joint_name(2), "move_2");
}

TEST(PlaceSupports, WhatCannotBePlacedIsReportedAtItsPlace) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node supports = YAML::Load("- {part: block}\n- {part: rod}\n- {part: rood, end: start}\n");
  const auto placed = rf::tagging::place_supports(supports, y, found);
  for (const auto& p : placed) EXPECT_EQ(p.kind, Kind::Failed);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:1:10: error: supports[0]: part 'block' is ground: it is fixed already"));
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:2:3: error: supports[1]: 'rod' is a soft part: say where to hold it"));
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:3:10: error: supports[2]: no part 'rood' (did you mean 'rod'?)"));
}

}  // namespace
