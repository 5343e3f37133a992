// tests/importer/read_in_child_test.cpp — a reader run in a child process hands back its parts, frames and
// diagnostics unchanged, and its crash, abort, exception or endless loop becomes an error naming the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "importer/import_assembly.hpp"
#include "importer/read_in_child.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::importer {
namespace {

using ::testing::HasSubstr;

Assembly two_parts_and_a_frame(DiagnosticSink& sink) {
  sink.warning({"a.glb", 3, 4}, "a warning");
  sink.error({"a.glb"}, "an error");
  Assembly a;
  Part p;
  p.name = "arm/link";
  p.source_file = "a.glb";
  p.mesh.V.resize(5, 3);
  for (int k = 0; k < 15; ++k) p.mesh.V(k % 5, k / 5) = 0.1 * k - 1.0 / 3.0;
  p.mesh.F.resize(2, 3);
  p.mesh.F << 0, 1, 2, 2, 3, 4;
  p.X_WP.R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  p.X_WP.p = Vec3(1, -2, 3);
  p.scale = Vec3(1, 2, 0.5);
  a.parts.push_back(p);
  Part empty;
  empty.name = "empty";
  a.parts.push_back(empty);
  a.frames.push_back({"marker", p.X_WP, "a.glb"});
  return a;
}

TEST(ReadInChild, HandsBackPartsFramesAndDiagnosticsUnchanged) {
  DiagnosticSink here, there;
  const Assembly want = two_parts_and_a_frame(here);
  const Assembly got = read_in_child(two_parts_and_a_frame, "a.glb", 60, there);
  EXPECT_EQ(there.format_all(), here.format_all());
  ASSERT_EQ(got.parts.size(), 2u);
  EXPECT_EQ(got.parts[0].name, "arm/link");
  EXPECT_EQ(got.parts[0].source_file, "a.glb");
  EXPECT_EQ(got.parts[0].mesh.V, want.parts[0].mesh.V);  // bit for bit
  EXPECT_EQ(got.parts[0].mesh.F, want.parts[0].mesh.F);
  EXPECT_EQ(got.parts[0].X_WP.R, want.parts[0].X_WP.R);
  EXPECT_EQ(got.parts[0].X_WP.p, want.parts[0].X_WP.p);
  EXPECT_EQ(got.parts[0].scale, want.parts[0].scale);
  EXPECT_EQ(got.parts[1].mesh.n_vertices(), 0);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].name, "marker");
  EXPECT_EQ(got.frames[0].X_WF.p, want.parts[0].X_WP.p);
}

std::string error_of(const std::function<Assembly(DiagnosticSink&)>& read, double limit = 60) {
  DiagnosticSink sink;
  const Assembly a = read_in_child(read, "bad.fbx", limit, sink);
  EXPECT_TRUE(a.parts.empty());
  EXPECT_EQ(sink.error_count(), 1);
  return sink.format_all();
}

TEST(ReadInChild, CrashAbortAndExceptionBecomeErrors) {
  EXPECT_THAT(error_of([](DiagnosticSink&) -> Assembly { std::abort(); }),
              HasSubstr("bad.fbx: error: the mesh reader (assimp) crashed on this file (Aborted)"));
  EXPECT_THAT(error_of([](DiagnosticSink&) -> Assembly {
                std::raise(SIGSEGV);
                return {};
              }),
              HasSubstr("bad.fbx: error: the mesh reader (assimp) crashed on this file (Segmentation fault)"));
  EXPECT_THAT(error_of([](DiagnosticSink&) -> Assembly { throw std::runtime_error("bad chunk"); }),
              HasSubstr("bad.fbx: error: reading failed: bad chunk"));
}

TEST(ReadInChild, EndlessReaderIsStoppedAtTheTimeLimit) {
  EXPECT_THAT(error_of(
                  [](DiagnosticSink&) -> Assembly {
                    for (volatile int i = 0;; i = i + 1) {
                    }
                  },
                  0.2),
              HasSubstr("bad.fbx: error: reading stopped after 0 s (the reader did not finish"));
}

std::string read_file_bytes(const std::string& name) {
  std::ifstream in(rf::test::source_path("tests/importer/data/" + name).string(), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Inputs fuzz/fuzz_mesh_import found crashing assimp 5.2.5 inside its readers, fed as the fuzzer feeds them
// (the first byte picks the format hint): a 3MF whose root model part cannot be opened (ai_assert, abort) and
// an OFF file with binary garbage in its first face line (segmentation fault).
TEST(ReadInChild, AssimpCrashesFoundByTheFuzzerAreErrors) {
  for (const char* name : {"fuzz_crash_3mf_no_root_stream.bin", "fuzz_crash_off_face_count.bin"}) {
    const std::string bytes = read_file_bytes(name);
    ASSERT_GT(bytes.size(), 1u) << name;
    static const char* const kHints[] = {"", "stl", "obj", "ply", "off", "gltf", "glb", "3mf", "dae", "fbx"};
    DiagnosticSink sink;
    const Assembly a = import_mesh_from_memory(bytes.data() + 1, bytes.size() - 1, kHints[bytes[0] % 10], name, {}, sink);
    EXPECT_TRUE(a.parts.empty()) << name;
    EXPECT_THAT(sink.format_all(), HasSubstr(std::string(name) + ": error: the mesh reader (assimp) crashed on this file"));
  }
}

}  // namespace
}  // namespace rf::importer
