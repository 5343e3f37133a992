// tests/tagging/select_parts_test.cpp — parts selected by name and by pattern from a hand-made assembly: a
// name takes its part, a pattern what the entries above left, and a part has exactly one role.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "importer/primitive_meshes.hpp"
#include "tagging/select_parts.hpp"

namespace {

void three_blocks(rf::tagging::ProjectItems& found) {
  for (const char* name : {"base", "plate_1", "plate_2"}) {
    rf::importer::Part p;
    p.name = name;
    p.mesh = rf::importer::make_box(rf::Vec3(0.1, 0.1, 0.1));
    found.assembly.parts.push_back(p);
  }
}

TEST(SelectParts, ANameTakesItsPartAndAPatternWhatIsLeft) {
  rf::tagging::ProjectItems found;
  three_blocks(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node parts = YAML::Load("- {select: plate_1, role: ground}\n- {select: '*', role: ground}\n");
  rf::tagging::select_parts(parts, YAML::Node(), y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(found.items.size(), 2u);
  ASSERT_EQ(found.items[0].parts.size(), 1u);
  EXPECT_EQ(found.items[0].parts[0]->name, "plate_1");
  ASSERT_EQ(found.items[1].parts.size(), 2u);  // base and plate_2
  EXPECT_EQ(found.surfaces.size(), 3u);
  EXPECT_EQ(found.alias.at("plate_2"), 1);
}

TEST(SelectParts, APartHasExactlyOneRole) {
  rf::tagging::ProjectItems found;
  three_blocks(found);
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node parts = YAML::Load("- {select: base, role: ground}\n- {select: [base, plat*], role: ground}\n"
                                      "- {select: bse, role: ground}\n");
  rf::tagging::select_parts(parts, YAML::Node(), y, found);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:2:12: error: parts[1]: part 'base' is already selected at line 1 "
                                        "(a part has exactly one role)"));
  EXPECT_THAT(all, ::testing::HasSubstr("p.yaml:3:12: error: parts[2]: 'bse' matches no part (did you mean 'base'?)"));
}

}  // namespace
