// tests/importer/read_step_test.cpp — the project-made gripper assembly (samples/import, written by
// rf_make_sample_step with OpenCASCADE): assembly tree, instance names, placements, and agreement with its
// glTF mesh export within the tessellation error.
#include <gtest/gtest.h>

#include <map>

#include "importer/import_assembly.hpp"
#include "importer/read_step.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::importer {
namespace {

const std::string kDir = rf::test::source_path("samples/import/").string();

// Closed-form figures of the sample (m): palm 60x40x10 mm; finger 8x8x50 mm box + r 4 x 6 mm cylinder;
// mount r 10 x 20 mm cylinder.
const double kPalm = 0.06 * 0.04 * 0.01;
const double kFinger = 0.008 * 0.008 * 0.05 + M_PI * 0.004 * 0.004 * 0.006;
const double kMount = M_PI * 0.01 * 0.01 * 0.02;

std::string leaf(const std::string& name) { return name.substr(name.rfind('/') + 1); }

TEST(ReadStep, GripperAssemblyTreeNamesAndPlacements) {
  if (!step_supported()) GTEST_SKIP() << "built without OpenCASCADE";
  DiagnosticSink sink;
  ImportOptions opt;
  opt.step_linear_deflection = 1e-4;
  const Assembly a = import_assembly(kDir + "gripper.step", opt, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(a.parts.size(), 4u);
  std::map<std::string, const Part*> by_name;
  for (const auto& p : a.parts) by_name[p.name] = &p;
  ASSERT_TRUE(by_name.count("gripper/palm"));
  ASSERT_TRUE(by_name.count("gripper/hand/finger_l"));
  ASSERT_TRUE(by_name.count("gripper/hand/finger_r"));
  ASSERT_TRUE(by_name.count("gripper/tool_mount"));
  EXPECT_NE(a.find_frame("gripper/hand"), nullptr);
  const Part& fl = *by_name["gripper/hand/finger_l"];
  ASSERT_TRUE(fl.mass);
  EXPECT_NEAR(fl.mass->volume / kFinger, 1.0, 2e-3);
  // hand at z = 10 mm turned 90 deg about z; finger_l at x = -20 mm in the hand -> y = -20 mm in world.
  EXPECT_LE((fl.X_WP.p - Vec3(0, -0.02, 0.01)).norm(), 1e-12);
  EXPECT_NEAR(fl.mass->com_W.y(), -0.02, 1e-6);
  EXPECT_NEAR(by_name["gripper/palm"]->mass->volume, kPalm, 1e-12);
  EXPECT_NEAR(by_name["gripper/tool_mount"]->mass->volume / kMount, 1.0, 2e-3);
}

TEST(ReadStep, StepAndItsMeshExportGiveTheSameParts) {
  if (!step_supported()) GTEST_SKIP() << "built without OpenCASCADE";
  DiagnosticSink sink;
  const Assembly step = import_assembly(kDir + "gripper.step", {}, sink);
  const Assembly glb = import_assembly(kDir + "gripper.glb", {}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(step.parts.size(), glb.parts.size());
  std::map<std::string, const Part*> mesh_by_leaf;
  for (const auto& p : glb.parts) mesh_by_leaf[leaf(p.name)] = &p;
  for (const auto& p : step.parts) {
    ASSERT_TRUE(mesh_by_leaf.count(leaf(p.name))) << p.name << " missing from the glTF";
    const Part& q = *mesh_by_leaf[leaf(p.name)];
    ASSERT_TRUE(p.mass && q.mass) << p.name;
    EXPECT_NEAR(p.mass->volume / q.mass->volume, 1.0, 5e-3) << p.name;     // both tessellations
    EXPECT_LE((p.mass->com_W - q.mass->com_W).norm(), 1e-5) << p.name;
    EXPECT_LE((p.mass->I_com_W - q.mass->I_com_W).norm(), 1e-2 * p.mass->I_com_W.norm()) << p.name;
  }
}

}  // namespace
}  // namespace rf::importer
