// tests/model/write_spec_project_test.cpp — the models that the sample projects (samples/*/project.yaml)
// resolve into, written by write_spec and read back equal, written again to the same_pose text, and compiled to
// the same_pose solver Model's node poses and elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "model/compare_spec.hpp"
#include "model/compile_model.hpp"
#include "model/write_spec.hpp"
#include "tagging/resolve_project.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> sample_projects() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(rf::test::source_path("samples")))
    if (e.is_directory() && fs::is_regular_file(e.path() / "project.yaml")) files.push_back(e.path() / "project.yaml");
  std::sort(files.begin(), files.end());
  return files;
}

bool same_pose(const SE3& a, const SE3& b) { return a.R == b.R && a.p == b.p; }

TEST(WriteSpecProject, EverySampleProjectModelRoundTrips) {
  const std::vector<fs::path> files = sample_projects();
  ASSERT_GE(files.size(), 5u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    DiagnosticSink sink;
    const tagging::ResolvedProject project = tagging::resolve_project(file.string(), {}, sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    const std::string text = model::write_spec(project.spec);
    const model::Spec back = model::read_spec_from_string(text, file.string(), sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all() << "\n--- written:\n" << text;
    const std::string diff = model::first_difference(project.spec, back);
    EXPECT_EQ(diff, "") << "read(write(s)) differs at " << diff;
    EXPECT_EQ(model::write_spec(back), text) << "write(read(write(s))) is not write(s)";

    const solver::Model a = model::compile_model(project.spec, sink), b = model::compile_model(back, sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    ASSERT_EQ(a.n_nodes, b.n_nodes);
    ASSERT_EQ(a.n_elements, b.n_elements);
    for (int i = 0; i < a.n_nodes; ++i) EXPECT_TRUE(same_pose(a.node_X0[i], b.node_X0[i])) << "node " << i;
    for (int e = 0; e < a.n_elements; ++e) {
      EXPECT_TRUE(same_pose(a.elem_X_NA[e], b.elem_X_NA[e]) && same_pose(a.elem_X_NB[e], b.elem_X_NB[e])) << "element " << e;
      EXPECT_EQ(a.elem_stiffness[e], b.elem_stiffness[e]) << "element " << e;
      EXPECT_EQ(a.elem_mass[e], b.elem_mass[e]) << "element " << e;
      EXPECT_EQ(a.elem_strain0[e], b.elem_strain0[e]) << "element " << e;
    }
  }
}

}  // namespace
