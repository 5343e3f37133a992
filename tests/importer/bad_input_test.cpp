// tests/importer/bad_input_test.cpp — every kind of bad input gives a message naming the file (and part),
// never a crash, a hang or an empty model without an error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "importer/import_assembly.hpp"
#include "importer/part_label.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/read_step.hpp"
#include "tests/importer/importer_test_utils.hpp"

namespace rf::importer {
namespace {

using ::testing::ContainsRegex;
using test::temp_dir;
using test::write_file;

std::string import_errors(const std::string& file, const ImportOptions& opt = {}) {
  DiagnosticSink sink;
  const Assembly a = import_assembly(file, opt, sink);
  EXPECT_TRUE(sink.has_errors()) << file << " gave no error; parts: " << a.parts.size();
  return sink.format_all();
}

TEST(BadInput, EmptyAndMissingFiles) {
  const auto dir = temp_dir("empty");
  for (const char* name : {"empty.stl", "empty.obj", "empty.step", "empty.urdf", "empty.glb"}) {
    const auto f = write_file(dir, name, "");
    EXPECT_THAT(import_errors(f.string()), ContainsRegex(std::string(name) + ": error: the file is empty"));
  }
  EXPECT_THAT(import_errors((dir / "nope.stl").string()), ContainsRegex("nope.stl: error: no such file"));
}

TEST(BadInput, TruncatedAndCorruptedMeshes) {
  const auto dir = temp_dir("corrupt");
  const std::string stl = test::binary_stl(make_box(Vec3::Ones()));
  const auto truncated = write_file(dir, "truncated.stl", stl.substr(0, 84 + 50 * 5 + 17));
  EXPECT_THAT(import_errors(truncated.string()), ContainsRegex("truncated.stl: error: "));
  const auto garbage = write_file(dir, "garbage.obj", std::string("v 1 2\nf 1 2 3 4 5\n\x01\x02\xff", 22));
  const std::string msg = import_errors(garbage.string());
  EXPECT_THAT(msg, ContainsRegex("garbage.obj: error: "));
  const auto noise = write_file(dir, "noise.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
  EXPECT_THAT(import_errors(noise.string()), ContainsRegex("noise.ply: error: "));
  const auto badglb = write_file(dir, "bad.glb", std::string("glTF\x02\0\0\0\xff\xff\xff\x7f", 12));
  EXPECT_THAT(import_errors(badglb.string()), ContainsRegex("bad.glb: error: "));
}

// A binary STL cut short (a copy interrupted, a download stopped) says so, with what the header promised and what
// is there; so do one shorter than its header and one with bytes past its last triangle.
TEST(BadInput, TruncatedBinaryStlSaysTruncated) {
  const auto dir = temp_dir("truncated_stl");
  const std::string stl = test::binary_stl(make_box(Vec3::Ones()));  // 12 triangles
  const auto cut = write_file(dir, "cut.stl", stl.substr(0, 84 + 50 * 5 + 17));
  EXPECT_THAT(import_errors(cut.string()),
              ContainsRegex("cut.stl: error: truncated binary STL: the header counts 12 triangles \\(684 bytes\\) but "
                            "the file has 351 bytes \\(5 whole triangles\\)"));
  const auto header = write_file(dir, "header.stl", stl.substr(0, 60));
  EXPECT_THAT(import_errors(header.string()),
              ContainsRegex("header.stl: error: truncated binary STL: 60 bytes, shorter than the 84-byte header"));
  const auto longer = write_file(dir, "longer.stl", stl + std::string(7, '\0'));
  EXPECT_THAT(import_errors(longer.string()), ContainsRegex("longer.stl: error: binary STL with 7 bytes past its last triangle"));
}

TEST(BadInput, WrongExtensionIsDetectedFromTheContent) {
  const auto dir = temp_dir("ext");
  const auto f = write_file(dir, "really_an_stl.obj", test::binary_stl(make_box(Vec3::Ones())));
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_THAT(sink.format_all(), ContainsRegex("really_an_stl.obj: warning: the content is stl, not '.obj'"));
  EXPECT_NEAR(a.parts[0].mass->volume, 1.0, 1e-9);
}

TEST(BadInput, NanInfiniteAndGiganticCoordinates) {
  const auto dir = temp_dir("coords");
  TriMesh box = make_box(Vec3::Ones());
  std::string text = test::ascii_stl(box, "boxy");
  const auto nan_f = write_file(dir, "nan.stl", std::string(text).replace(text.find("vertex ") + 7, 1, "nan "));
  EXPECT_THAT(import_errors(nan_f.string()), ContainsRegex("nan.stl: error: part '.*': .*NaN or infinite; part dropped"));
  const auto inf_f = write_file(dir, "inf.stl", std::string(text).replace(text.find("vertex ") + 7, 1, "inf "));
  EXPECT_THAT(import_errors(inf_f.string()), ContainsRegex("inf.stl: error: part '.*': .*NaN or infinite"));
  box.V *= 1e30;
  const auto big = write_file(dir, "huge.stl", test::binary_stl(box));
  EXPECT_THAT(import_errors(big.string()), ContainsRegex("huge.stl: error: part 'huge': coordinates reach 5e\\+29"));
}

// A part named after its file (an OBJ object "finger.obj", a STEP product named like its file) is not named
// twice: "finger.obj: error: part 'finger.obj': ..." says the same thing two times.
TEST(BadInput, PartNamedAfterItsFileIsNamedOnce) {
  const auto f = write_file(temp_dir("named"), "finger.obj",
                            "o finger.obj\nv nan 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  EXPECT_THAT(import_errors(f.string()),
              ContainsRegex("finger.obj: error: 3 coordinates are NaN or infinite; part dropped"));
  EXPECT_EQ(part_label("finger.obj", "/some/dir/finger.obj"), "");
  EXPECT_EQ(part_label("finger", "/some/dir/finger.obj"), "part 'finger': ");
  EXPECT_EQ(part_label("arm/finger.obj", "finger.obj"), "part 'arm/finger.obj': ");
}

TEST(BadInput, ZeroAreaMesh) {
  TriMesh flat;
  flat.V.resize(4, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;  // collinear points
  flat.F.resize(2, 3);
  flat.F << 0, 1, 2, 1, 2, 3;
  const auto f = write_file(temp_dir("flat"), "flat.stl", test::ascii_stl(flat));
  EXPECT_THAT(import_errors(f.string()),
              ContainsRegex("flat.stl: error: (part 'part': all 2 triangles have zero area|.*no triangle)"));
}

TEST(BadInput, SceneWithoutGeometryIsAnError) {
  const auto dir = temp_dir("nogeom");
  const auto f = write_file(dir, "empty_scene.gltf",
                            R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "lonely"}]})");
  EXPECT_THAT(import_errors(f.string()), ContainsRegex("empty_scene.gltf: error: .*no triangle geometry"));
}

TEST(BadInput, UrdfWithMissingMeshNamesTheLink) {
  const auto dir = temp_dir("urdf_missing");
  write_file(dir, "box.stl", test::binary_stl(make_box(Vec3::Constant(0.1))));
  const auto f = write_file(dir, "robot.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base"><visual><geometry><mesh filename="box.stl"/></geometry></visual></link>
  <link name="arm"><visual><geometry><mesh filename="package://nowhere/meshes/arm.stl"/></geometry></visual></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  EXPECT_THAT(sink.format_all(),
              ContainsRegex("robot.urdf: error: link 'arm': visual mesh 'package://nowhere/meshes/arm.stl' not found"));
  EXPECT_EQ(a.parts.size(), 1u);  // the base is still read
  EXPECT_EQ(a.joints.size(), 1u);
  const auto bad = write_file(dir, "broken.urdf", "<robot name='x'><link name='a'><joint></robot>");
  EXPECT_THAT(import_errors(bad.string()), ContainsRegex("broken.urdf: error: cannot read the URDF"));
}

TEST(BadInput, StepWithoutSolids) {
  if (!step_supported()) GTEST_SKIP() << "built without OpenCASCADE";
  const auto dir = temp_dir("step");
  const auto f = write_file(dir, "points.step", R"(ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('no solids'),'2;1');
FILE_NAME('points.step','2024-01-01T00:00:00',(''),(''),'','','');
FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));
ENDSEC;
DATA;
#1=CARTESIAN_POINT('',(0.,0.,0.));
ENDSEC;
END-ISO-10303-21;
)");
  EXPECT_THAT(import_errors(f.string()), ContainsRegex("points.step: error: .*(no solids|no shape)"));
  const auto junk = write_file(dir, "junk.stp", "ISO-10303-21;\nHEADER;\nthis is not STEP\n");
  EXPECT_THAT(import_errors(junk.string()), ContainsRegex("junk.stp: error: "));
}

// Found by the fuzzer (a mutation of tests/importer/data/tetra.ply): a face with no index made assimp's
// Triangulate abort(). The PLY check now stops this file earlier, at the first face line without its indices.
TEST(BadInput, PlyFaceWithoutIndicesIsRejectedNotAborted) {
  const auto f = rf::test::source_path("tests/importer/data/corrupt_face_ply.bin").string();
  EXPECT_THAT(import_errors(f), ContainsRegex("corrupt_face_ply.bin:18: error: PLY element 'face' \\(header line 8\\) "
                                              "instance 4 of 4: list length 'element' is not a whole number"));
  // A well-formed file with an empty face passes the PLY check and reaches the check before Triangulate.
  const auto dir = temp_dir("emptyface");
  const auto g = write_file(dir, "empty_face.ply",
                            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n");
  EXPECT_THAT(import_errors(g.string()), ContainsRegex("empty_face.ply: error: corrupted mesh 0: face 1 has no vertices"));
}

TEST(BadInput, FromMemoryNeverThrows) {
  const std::string bytes[] = {"", "solid x\nfacet", std::string(84, '\0'), "ply\nformat binary_little_endian 1.0\n"};
  for (const auto& b : bytes) {
    DiagnosticSink sink;
    EXPECT_NO_THROW(import_mesh_from_memory(b.data(), b.size(), "", "mem", {}, sink));
  }
}

}  // namespace
}  // namespace rf::importer
