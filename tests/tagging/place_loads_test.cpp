// tests/tagging/place_loads_test.cpp — loads placed on hand-made items: point loads at a soft part's end,
// distributed loads along it, and the messages of loads on the ground or without an end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tagging/place_loads.hpp"
#include "tests/tagging/pass_fixtures.hpp"

namespace {

using Kind = rf::tagging::LoadPlacement::Kind;

TEST(PlaceLoads, PointAndDistributedLoadsFindTheirPointAndBeam) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node loads = YAML::Load(
      "- {type: force, part: rod, end: end, value: [0, 0, -1]}\n"
      "- {type: distributed_force, part: rod, value: [0, 0, -2]}\n"
      "- {type: gravity, value: [0, 0, -9.81]}\n");
  const auto placed = rf::tagging::place_loads(loads, y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(placed.size(), 3u);
  EXPECT_EQ(placed[0].kind, Kind::OnPart);
  EXPECT_EQ(placed[0].point, "rod.end");
  EXPECT_EQ(placed[1].kind, Kind::OnPart);
  EXPECT_EQ(placed[1].beam, "rod");
  EXPECT_EQ(placed[2].kind, Kind::AsWritten);
}

TEST(PlaceLoads, BendingActuationBecomesAnActiveStressOverTheGivenLength) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node loads = YAML::Load("- {type: bending_actuation, part: rod, moment: [0, 2, 0], from: 0.2, to: 0.8}\n");
  const auto placed = rf::tagging::place_loads(loads, y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(placed.size(), 1u);
  ASSERT_EQ(placed[0].kind, Kind::Actuation);
  const rf::model::LoadSpec& a = placed[0].actuation;
  EXPECT_EQ(a.kind, rf::model::LoadSpec::Kind::ActiveStress);
  EXPECT_EQ(a.beam, "rod");
  EXPECT_EQ(a.first_station, 2);
  EXPECT_EQ(a.last_station, 8);
  EXPECT_EQ(a.stress(4), 2.0);  // the stations' frames are the world's: the moment about y is M2
}

TEST(PlaceLoads, LoadsThatCannotBePlacedAreReportedAtTheirPlace) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node loads = YAML::Load("- {type: force, part: block, value: [1, 0, 0]}\n"
                                      "- {type: moment, part: rod, value: [1, 0, 0]}\n");
  const auto placed = rf::tagging::place_loads(loads, y, found);
  for (const auto& p : placed) EXPECT_EQ(p.kind, Kind::Failed);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:1:23: error: loads[0]: part 'block' is ground: a load on it does nothing"));
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:2:3: error: loads[1]: a load on soft part 'rod' needs end: start or end"));
}

}  // namespace
