// tests/importer/read_binary_stl_test.cpp — the in-process binary STL reader gives what assimp gives, and
// refuses what is not a whole binary STL.
#include <gtest/gtest.h>

#include "importer/import_assembly.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/read_assimp.hpp"
#include "importer/read_binary_stl.hpp"
#include "tests/importer/importer_test_utils.hpp"

namespace rf::importer {
namespace {

TEST(ReadBinaryStl, SameMeshAsAssimp) {
  TriMesh m = make_sphere(0.3, 12);
  m.V.rowwise() += Vec3(1.5, -2.0, 0.25).transpose();
  const auto f = test::write_file(test::temp_dir("stlb"), "ball.stl", test::binary_stl(m));
  DiagnosticSink sink;
  const Assembly direct = read_binary_stl_file(f.string(), sink);
  const Assembly by_assimp = read_assimp(f.string(), {}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(direct.parts.size(), 1u);
  ASSERT_EQ(by_assimp.parts.size(), 1u);
  const Part &a = direct.parts[0], &b = by_assimp.parts[0];
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.name, "ball");
  EXPECT_EQ(a.source_file, f.string());
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  ASSERT_EQ(a.mesh.n_faces(), 2 * 12 * 6 - 2 * 12);  // 12 segments, 6 rings: two triangles a quad, one at a pole
  EXPECT_EQ(a.mesh.F, b.mesh.F);
  EXPECT_EQ(a.mesh.V, b.mesh.V);  // both widen the same floats to double
  EXPECT_TRUE(b.X_WP.R.isIdentity() && b.X_WP.p.isZero() && b.scale.isOnes());
}

TEST(ReadBinaryStl, OnlyWholeBinaryFilesAndTheyMustHoldTriangles) {
  const std::string box = test::binary_stl(make_box(Vec3::Ones()));
  EXPECT_TRUE(is_exact_binary_stl(box.data(), box.size(), box.size()));
  EXPECT_FALSE(is_exact_binary_stl(box.data(), box.size(), box.size() - 1));
  EXPECT_FALSE(is_exact_binary_stl(box.data(), 83, 83));
  DiagnosticSink sink;
  const std::string empty(84, '\0');  // header and a count of 0
  EXPECT_TRUE(read_binary_stl(empty.data(), empty.size(), "none.stl", sink).parts.empty());
  EXPECT_NE(sink.format_all().find("none.stl: error: the binary STL holds no triangle"), std::string::npos)
      << sink.format_all();
  DiagnosticSink sink2;
  EXPECT_TRUE(read_binary_stl(box.data(), box.size() - 10, "cut.stl", sink2).parts.empty());
  EXPECT_NE(sink2.format_all().find("cut.stl: error: not a binary STL"), std::string::npos) << sink2.format_all();
}

TEST(ReadBinaryStl, ImportReadsItInThisProcess) {
  // A file the direct reader takes cannot reach the child process, so no child can time out on it.
  const auto f = test::write_file(test::temp_dir("stlb_here"), "cube.stl", test::binary_stl(make_box(Vec3::Ones())));
  ImportOptions opt;
  opt.read_time_limit = 1e-9;  // a child would be stopped at once
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), opt, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_NEAR(a.parts[0].mass->volume, 1.0, 1e-12);
}

}  // namespace
}  // namespace rf::importer
