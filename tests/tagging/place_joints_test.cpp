// tests/tagging/place_joints_test.cpp — joints placed on parts from hand-made items: a marker's frame, the
// nearer end of a soft part, and the placement written into the entry for the model reader.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tagging/place_joints.hpp"
#include "tests/tagging/pass_fixtures.hpp"

namespace {

using rf::Vec3;

TEST(PlaceJoints, AMarkerGivesTheFrameAndTheSoftPartItsNearerEnd) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  YAML::Node joints = YAML::Load("- {name: pin, type: revolute, a: block, b: rod, marker: hinge}\n");
  const auto placed = rf::tagging::place_joints(joints, y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(placed.size(), 1u);
  const auto& p = placed[0];
  EXPECT_EQ(*p.position, Vec3(1, 0, 0));
  EXPECT_EQ(*p.axis, Vec3(0, 1, 0));
  EXPECT_EQ(*p.x_axis, Vec3(1, 0, 0));
  EXPECT_EQ(*p.a, "ground");
  EXPECT_EQ(*p.b, "rod.end");  // the marker sits at the rod's far end
  EXPECT_THAT(found.choices, ::testing::ElementsAre(::testing::HasSubstr("frame from marker 'hinge'")));

  rf::tagging::apply_joint_placement(joints[0], p);
  EXPECT_FALSE(joints[0]["marker"]);
  EXPECT_EQ(joints[0]["b"].Scalar(), "rod.end");
  EXPECT_EQ(joints[0]["position"][0].Scalar(), "1");
}

TEST(PlaceJoints, ASoftPartWithoutAPositionIsReportedAtTheSide) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node joints = YAML::Load("- name: j\n  type: fixed\n  a: ground\n  b: rod\n");
  rf::tagging::place_joints(joints, y, found);
  EXPECT_THAT(sink.format_all(), ::testing::HasSubstr("p.yaml:4:6: error: joints[0] 'j': 'rod' is a soft part: give "
                                                      "the joint's position"));
}

TEST(PlaceJoints, AJointGivenInTheModelsFormIsLeftAsWritten) {
  rf::tagging::ProjectItems found;
  rf::test::rod_on_ground(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node joints = YAML::Load("- {name: j, type: revolute, a: ground, b: rod.start, axis: [0, 0, 2]}\n");
  const auto placed = rf::tagging::place_joints(joints, y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_FALSE(placed[0].position || placed[0].axis || placed[0].a || placed[0].b);
  EXPECT_TRUE(found.choices.empty());
}

}  // namespace
