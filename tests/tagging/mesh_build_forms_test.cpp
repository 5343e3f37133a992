// tests/tagging/mesh_build_forms_test.cpp — the project forms a mesh file's `rodforge build` resolves through:
// a support at every tip of a soft part (`end: tips`), and soft parts that become no beam left out
// (ResolveOptions::leave_out_failed_parts) while the others still make the model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "importer/primitive_meshes.hpp"
#include "tagging/resolve_project.hpp"
#include "tests/test_utils/obj_text.hpp"
#include "tests/topology/implicit_mesh.hpp"
#include "topology/swept_mesh.hpp"

namespace {

namespace fs = std::filesystem;
using rf::DiagnosticSink;
using rf::Vec3;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

fs::path forms_temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rodforge_mesh_build_forms_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// OBJ with one named object per mesh (each becomes a part).
void write_forms_obj(const fs::path& path, const std::vector<std::pair<std::string, rf::importer::TriMesh>>& meshes) {
  std::ofstream(path) << rf::test::obj_text(meshes);
}

rf::importer::TriMesh rod() {
  return rf::topology::make_swept_tube(rf::topology::straight_path(Vec3::Zero(), Vec3(0.2, 0, 0)),
                                       [](double) { return 0.005; }, [](double) { return 0.0; }, 32, 20);
}

// A Y of three capsules: the skeleton makes it three beams, the first from a free end to the junction.
rf::importer::TriMesh y_part() {
  namespace t = rf::topology::test;
  const double L = 0.05, r = 0.006;
  std::vector<t::Sdf> arms;
  for (int k = 0; k < 3; ++k)
    arms.push_back(t::capsule(Vec3::Zero(), Vec3(L * std::cos(2 * M_PI * k / 3), L * std::sin(2 * M_PI * k / 3), 0), r));
  return t::mesh_implicit(t::unite(arms), Vec3(-0.04, -0.06, -0.01), Vec3(0.06, 0.06, 0.01), 0.0015);
}

const char* kMaterial = "materials:\n  rubber: {E: 1.0e6, nu: 0.45, density: 1100}\n";

rf::tagging::ResolvedProject resolve_in(const fs::path& dir, const std::string& yaml, DiagnosticSink& sink,
                                     bool leave_out_failed_parts = false) {
  rf::tagging::ResolveOptions o;
  o.leave_out_failed_parts = leave_out_failed_parts;
  return rf::tagging::resolve_project_text(yaml, (dir / "project.yaml").string(), o, sink);
}

std::vector<std::string> support_points(const rf::tagging::ResolvedProject& p) {
  std::vector<std::string> points;
  for (const auto& s : p.spec.supports) points.push_back(s.point);
  return points;
}

TEST(SupportAtTips, AreAnUnbranchedPartsEnd) {
  const fs::path d = forms_temp_dir("rod_tips");
  write_forms_obj(d / "rod.obj", {{"rod", rod()}});
  DiagnosticSink sink;
  const auto p = resolve_in(d, std::string("geometry: rod.obj\n") + kMaterial +
                                "parts:\n  - {select: rod, role: soft, material: rubber, stations: 5}\n"
                                "supports:\n  - {part: rod, end: tips, type: pin}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_THAT(support_points(p), ElementsAre("rod.end"));
  EXPECT_EQ(p.spec.supports[0].kind, rf::model::SupportSpec::Kind::Pin);
}

// The root (the first beam's start) is the part's start; the tips are the free ends of the other branches,
// not the ends at the junction.
TEST(SupportAtTips, AreEveryFreeEndOfABranchedPartButItsRoot) {
  const fs::path d = forms_temp_dir("y_tips");
  write_forms_obj(d / "y.obj", {{"y", y_part()}});
  DiagnosticSink sink;
  const auto p = resolve_in(d, std::string("geometry: y.obj\n") + kMaterial +
                                "parts:\n  - {select: y, role: soft, material: rubber, stations: 8}\n"
                                "supports:\n  - {part: y, end: tips}\n  - {part: y, end: start}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.beams.size(), 3u);
  EXPECT_THAT(support_points(p), ElementsAre("y_2.end", "y_3.end", "y_1.start"));
}

TEST(SupportAtTips, AnyOtherEndIsAnErrorListingTheChoices) {
  const fs::path d = forms_temp_dir("bad_end");
  write_forms_obj(d / "rod.obj", {{"rod", rod()}});
  DiagnosticSink sink;
  resolve_in(d, std::string("geometry: rod.obj\n") + kMaterial +
                 "parts:\n  - {select: rod, role: soft, material: rubber, stations: 5}\n"
                 "supports:\n  - {part: rod, end: tip}\n",
          sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("project.yaml:7:22: error: supports[0]: end must be start, end or tips, not 'tip'"));
}

// A block too stocky for a beam next to a rod: by default the project fails; leaving failed parts out, the
// rod is the model, the block's problem is kept aside and the support on it is left out too.
std::string rod_and_block(const fs::path& d) {
  rf::importer::TriMesh block = rf::importer::make_box(Vec3(0.05, 0.04, 0.06));
  block.V.col(0).array() += 0.5;
  write_forms_obj(d / "two.obj", {{"rod", rod()}, {"block", block}});
  return std::string("geometry: two.obj\n") + kMaterial +
         "parts:\n  - {select: '*', role: soft, material: rubber, stations: 5}\n"
         "supports:\n  - {part: rod, end: start}\n  - {part: block, end: start}\n"
         "analysis: {type: static}\n";
}

TEST(LeaveOutFailedParts, OffAPartThatBecomesNoBeamFailsTheProject) {
  const fs::path d = forms_temp_dir("fails");
  DiagnosticSink sink;
  const auto p = resolve_in(d, rod_and_block(d), sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("part 'block' is not slender enough for a beam"));
  EXPECT_TRUE(p.left_out_parts.empty());
}

TEST(LeaveOutFailedParts, OnTheOtherPartsStillMakeTheModel) {
  const fs::path d = forms_temp_dir("left_out");
  DiagnosticSink sink;
  const auto p = resolve_in(d, rod_and_block(d), sink, true);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.beams.size(), 1u);
  EXPECT_EQ(p.spec.beams[0].name, "rod");
  EXPECT_THAT(support_points(p), ElementsAre("rod.start"));
  EXPECT_THAT(p.left_out_parts, ElementsAre("block"));
  std::ostringstream problems;
  for (const auto& diag : p.left_out_problems) problems << diag.format() << "\n";
  EXPECT_THAT(problems.str(), HasSubstr("error: part 'block' is not slender enough for a beam"));
  EXPECT_THAT(p.choices, ::testing::Contains(HasSubstr("supports[1]: left out with part 'block'")));
}

}  // namespace
