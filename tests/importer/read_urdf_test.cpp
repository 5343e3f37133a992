// tests/importer/read_urdf_test.cpp — a hand-written URDF: links placed by the joint tree at the zero
// configuration, primitives and a scaled mesh, joints with axes and limits, inertials, package:// lookup.
#include <gtest/gtest.h>

#include "importer/import_assembly.hpp"
#include "importer/mass_properties.hpp"
#include "importer/primitive_meshes.hpp"
#include "tests/importer/importer_test_utils.hpp"

namespace rf::importer {
namespace {

using test::temp_dir;
using test::write_file;

constexpr char kUrdf[] = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <visual><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.03" length="0.5"/></geometry></visual>
    <collision><geometry><mesh filename="package://armpkg/meshes/block_mm.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="tool"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2.5" effort="10" velocity="3"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="upper"/><child link="tool"/><origin xyz="0.5 0 0"/>
  </joint>
</robot>)";

TEST(ReadUrdf, PlacesLinksAtZeroConfigurationAndKeepsJoints) {
  const auto dir = temp_dir("urdf");
  std::filesystem::create_directories(dir / "armpkg" / "meshes");
  std::filesystem::create_directories(dir / "armpkg" / "urdf");
  write_file(dir / "armpkg" / "meshes", "block_mm.stl", test::binary_stl(make_box(Vec3(100, 20, 10))));
  const auto f = write_file(dir / "armpkg" / "urdf", "arm.urdf", kUrdf);
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(a.frames.size(), 3u);
  ASSERT_EQ(a.joints.size(), 2u);
  const Joint& sh = a.joints[0];
  EXPECT_EQ(sh.name, "shoulder");
  EXPECT_EQ(sh.type, "revolute");
  EXPECT_EQ(sh.parent_link, "base");
  EXPECT_EQ(sh.child_link, "upper");
  EXPECT_DOUBLE_EQ(*sh.lower, -2.0);
  EXPECT_DOUBLE_EQ(*sh.upper, 2.5);
  EXPECT_DOUBLE_EQ(*sh.effort, 10.0);
  EXPECT_LE((sh.axis_J - Vec3::UnitY()).norm(), 1e-12);
  // tool: 0.5 m along upper's x, which the shoulder turned to world y; upper is 0.1 m up.
  const Frame* tool = a.find_frame("tool");
  ASSERT_TRUE(tool);
  EXPECT_LE((tool->X_WF.p - Vec3(0, 0.5, 0.1)).norm(), 1e-12);
  const Part* block = a.find_part("upper/collision");
  ASSERT_TRUE(block);
  EXPECT_EQ(block->urdf_link, "upper");
  EXPECT_LE((block->scale - Vec3::Constant(0.001)).norm(), 1e-15);
  ASSERT_TRUE(block->mass);
  EXPECT_NEAR(block->mass->volume, 2e-5, 1e-12);  // 100 x 20 x 10 mm
  EXPECT_LE((block->mass->com_W - Vec3(0, 0, 0.1)).norm(), 1e-9);
  // The 100 mm side lies along world y after the shoulder's 90 deg yaw.
  const TriMesh W = world_mesh(*block);
  EXPECT_NEAR(test::box_max(W).y() - test::box_min(W).y(), 0.1, 1e-9);
  const Part* cyl = a.find_part("upper/visual");
  ASSERT_TRUE(cyl && cyl->mass);
  EXPECT_LE((cyl->mass->com_W - Vec3(0, 0, 0.35)).norm(), 1e-9);
  EXPECT_NE(a.find_part("tool/visual"), nullptr);
  ASSERT_EQ(a.inertials.size(), 1u);
  EXPECT_DOUBLE_EQ(a.inertials[0].mass, 2.0);
  EXPECT_LE((a.inertials[0].com_W - Vec3(0, 0, 0.05)).norm(), 1e-12);
}

TEST(ReadUrdf, CollisionOnly) {
  const auto dir = temp_dir("urdf_col");
  std::filesystem::create_directories(dir / "armpkg" / "meshes");
  write_file(dir / "armpkg" / "meshes", "block_mm.stl", test::binary_stl(make_box(Vec3(100, 20, 10))));
  const auto f = write_file(dir / "armpkg", "arm.urdf", kUrdf);
  ImportOptions opt;
  opt.urdf_geometry = UrdfGeometry::Collision;
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), opt, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_EQ(a.parts.size(), 2u);
  for (const auto& p : a.parts) EXPECT_EQ(p.role, "collision");
}

// A moving joint with `<axis xyz="0 0 0"/>` has no direction: refused with the file, the joint's line and its name
// (urdfdom would keep the zero axis, and the joint would become something else downstream).
TEST(ReadUrdf, ZeroJointAxisIsRefusedAtItsLine) {
  const auto dir = temp_dir("urdf_zero_axis");
  const auto f = write_file(dir, "arm.urdf", R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="forearm"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <joint name="elbow" type="revolute">
    <parent link="base"/><child link="forearm"/><axis xyz="0 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>)");
  DiagnosticSink sink;
  import_assembly(f.string(), {}, sink);
  ASSERT_TRUE(sink.has_errors());
  const std::string all = sink.format_all();
  EXPECT_NE(all.find(f.string() + ":5:3: error: joint 'elbow' (revolute): its axis is zero"), std::string::npos) << all;
}

// A document type declaration stops urdfdom's XML parser before <robot>: the message names it at its place.
TEST(ReadUrdf, DocumentTypeDeclarationIsNamedAtItsLine) {
  const auto dir = temp_dir("urdf_dtd");
  const auto f = write_file(dir, "arm.urdf", R"(<?xml version="1.0"?>
<!DOCTYPE robot [ <!ENTITY len "0.1"> ]>
<robot name="arm">
  <link name="base"><visual><geometry><box size="&len; 0.1 0.1"/></geometry></visual></link>
</robot>)");
  DiagnosticSink sink;
  import_assembly(f.string(), {}, sink);
  ASSERT_TRUE(sink.has_errors());
  EXPECT_EQ(sink.errors()[0].format(),
            f.string() + ":2:1: error: a document type declaration (<!DOCTYPE ...>) is not read in a URDF (urdfdom's "
                         "XML parser stops there); remove it, with any entities it declares");
}

// The URDF is text the user writes: a byte that is not UTF-8 is named at its place (common/utf8.hpp).
TEST(ReadUrdf, TextThatIsNotUtf8IsNamedAtItsPlace) {
  const auto dir = temp_dir("urdf_latin1");
  const auto f = write_file(dir, "arm.urdf",
                            "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n"
                            "  <link name=\"bras_d\xE9port\"><visual><geometry><box size=\"0.1 0.1 "
                            "0.1\"/></geometry></visual></link>\n</robot>\n");
  DiagnosticSink sink;
  import_assembly(f.string(), {}, sink);
  ASSERT_TRUE(sink.has_errors());
  EXPECT_EQ(sink.errors()[0].format(), f.string() +
                                           ":3:21: error: not UTF-8 text: the byte 0xE9 is not UTF-8 (text "
                                           "saved as Latin-1 or Windows-1252?); save the URDF as UTF-8");
}

// A fixed joint's axis means nothing, so a zero one there is accepted.
TEST(ReadUrdf, ZeroAxisOfAFixedJointIsAccepted) {
  const auto dir = temp_dir("urdf_zero_axis_fixed");
  const auto f = write_file(dir, "arm.urdf", R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="tool"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="tool"/><axis xyz="0 0 0"/></joint>
</robot>)");
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_EQ(a.joints.size(), 1u);
}

}  // namespace
}  // namespace rf::importer
