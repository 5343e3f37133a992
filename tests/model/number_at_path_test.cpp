// tests/model/number_at_path_test.cpp — numbers of a parsed model file changed by path (model/number_at_path.hpp):
// by key, by an item's name or index, by a vector's component; what a path that leads nowhere is told; and the
// changed file read as the model reader reads any other.
#include "model/number_at_path.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model/read_spec_yaml.hpp"
#include "model/spec.hpp"

namespace {

using ::testing::HasSubstr;

const char* const kModel = R"(title: two rods
beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1.0e5, GA2: 1.0e5, GA3: 1.0e5, GJ: 5.0, EI2: 5.0, EI3: 5.0}
  - name: link
    start: [1, 0, 0]
    end: [2, 0, 0]
    elements: 4
    section: {EA: 1.0e5, GA2: 1.0e5, GA3: 1.0e5, GJ: 5.0, EI2: 5.0, EI3: 5.0}
joints:
  - {name: elbow, type: revolute, a: rod.end, b: link.start, axis: [0, 1, 0], stiffness: 0.5}
supports:
  - {point: rod.start, type: clamp}
loads:
  - {type: force, point: link.end, value: [0, 0, -1]}
analysis: {type: static}
)";

YAML::Node parsed() { return YAML::Load(kModel); }

rf::model::Spec read(const YAML::Node& root, rf::DiagnosticSink& sink) {
  return rf::model::read_spec_from_node(root, "model.yaml", sink);
}

TEST(NumberAtPath, SetsAKeyAnItemByNameOrIndexAndAComponent) {
  YAML::Node root = parsed();
  EXPECT_EQ(rf::model::set_number_at_path(root, "joints.elbow.stiffness", 0.1), "");
  EXPECT_EQ(rf::model::set_number_at_path(root, "beams.link.section.EI2", 7.25), "");
  EXPECT_EQ(rf::model::set_number_at_path(root, "beams.0.section.GJ", 3.0), "");
  EXPECT_EQ(rf::model::set_number_at_path(root, "loads.0.value.2", -2.5), "");
  rf::DiagnosticSink sink;
  const rf::model::Spec spec = read(root, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  // 0.1 reads back as the same double: the value is written in the shortest exact form.
  EXPECT_EQ(spec.joints.at(0).stiffness, 0.1);
  EXPECT_EQ((*spec.beams.at(1).section.stiffness)(4, 4), 7.25);
  EXPECT_EQ((*spec.beams.at(0).section.stiffness)(3, 3), 3.0);
  EXPECT_EQ((*spec.beams.at(1).section.stiffness)(4, 4) - (*spec.beams.at(0).section.stiffness)(4, 4), 2.25);
  EXPECT_EQ(spec.loads.at(0).value.z(), -2.5);
}

TEST(NumberAtPath, APathThatLeadsNowhereSaysWhereAndWhatIsThere) {
  const YAML::Node root = parsed();
  EXPECT_THAT(
      rf::model::number_path_problem(root, "joints.elbw.stiffness"),
      HasSubstr("'joints' has no item 'elbw' (did you mean 'elbow'?); its items: elbow, or an index from 0 to 0"));
  // A key the file does not give is not added: the joint has no damping to vary.
  EXPECT_THAT(rf::model::number_path_problem(root, "joints.elbow.damping"),
              HasSubstr("'joints.elbow' has no 'damping'; it has: name, type, a, b, axis, stiffness (a path changes a "
                        "value the file gives; add it to the file first to vary it)"));
  EXPECT_THAT(rf::model::number_path_problem(root, "joints.elbow.stiff"),
              HasSubstr("has no 'stiff' (did you mean 'stiffness'?)"));  // a name it begins
  EXPECT_THAT(rf::model::number_path_problem(root, "joints.elbow.stifnfess"),
              HasSubstr("has no 'stifnfess' (did you mean 'stiffness'?)"));  // the closest
  EXPECT_THAT(rf::model::number_path_problem(root, "beams.rod.section"), HasSubstr("is a map, not a number"));
  EXPECT_THAT(rf::model::number_path_problem(root, "title"),
              HasSubstr("'title' is the string 'two rods', not a number"));
  EXPECT_THAT(rf::model::number_path_problem(root, "loads.0.value.3"), HasSubstr("an index from 0 to 2"));
  EXPECT_THAT(rf::model::number_path_problem(root, "beams.rod.elements.x"),
              HasSubstr("is the number 4, which has no 'x'"));
  EXPECT_THAT(rf::model::number_path_problem(root, "beams..rod"), HasSubstr("an empty segment"));
  EXPECT_THAT(rf::model::number_path_problem(root, ""), HasSubstr("an empty path"));
}

TEST(NumberAtPath, AFailedSetChangesNothingAndAddsNoKey) {
  YAML::Node root = parsed();
  const std::string before = YAML::Dump(root);
  EXPECT_NE(rf::model::set_number_at_path(root, "joints.elbow.damping", 1.0), "");
  EXPECT_NE(rf::model::set_number_at_path(root, "analysis.duration", 1.0), "");
  EXPECT_EQ(YAML::Dump(root), before);
}

TEST(NumberAtPath, AChangedValueIsCheckedByTheReaderAtItsPlace) {
  YAML::Node root = parsed();
  ASSERT_EQ(rf::model::set_number_at_path(root, "joints.elbow.stiffness", -1.0), "");
  rf::DiagnosticSink sink;
  read(root, sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("model.yaml:14:90: error: joints[0]: stiffness must be >= 0, got -1"));
}

}  // namespace
