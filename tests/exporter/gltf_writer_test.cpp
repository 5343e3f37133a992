// tests/exporter/gltf_writer_test.cpp — the animated GLB read back byte by byte: morph targets written in place
// (every frame kept) and copied (more frames than reserved, evenly subsampled), and frames with repeated
// times left out of the animation; each checked by the Khronos glTF validator when it is installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exporter/gltf_writer.hpp"
#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"

namespace fs = std::filesystem;
using rf::exporter::GltfAnimationWriter;

namespace {

struct Glb {
  nlohmann::json doc;
  std::string bin;
};
Glb read_glb(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Glb g;
  std::uint32_t head[5];
  if (all.size() < 20) return g;
  std::memcpy(head, all.data(), 20);
  EXPECT_EQ(head[0], 0x46546C67u);
  EXPECT_EQ(head[2], all.size());  // total length as declared
  g.doc = nlohmann::json::parse(all.substr(20, head[3]));
  const std::size_t bin_at = 20 + head[3];
  std::uint32_t bin_head[2];
  std::memcpy(bin_head, all.data() + bin_at, 8);
  EXPECT_EQ(bin_head[1], 0x004E4942u);
  g.bin = all.substr(bin_at + 8, bin_head[0]);
  return g;
}

// The floats of accessor `a`.
std::vector<float> accessor_floats(const Glb& g, int a) {
  const auto& acc = g.doc["accessors"][a];
  const auto& view = g.doc["bufferViews"][acc["bufferView"].get<int>()];
  const std::size_t n = acc["count"].get<std::size_t>() * (acc["type"] == "VEC3" ? 3 : 1);
  std::vector<float> v(n);
  std::memcpy(v.data(), g.bin.data() + view["byteOffset"].get<std::size_t>(), n * 4);
  return v;
}

void expect_valid(const fs::path& f) {
  if (!rf::test::have_gltf_validator()) return;  // exporter_test requires the validator in CI; here it is an extra check
  const auto r = rf::test::run_command(rf::test::kNode + " " + rf::test::source_path("tools/validate_gltf.js").string() +
                                       " " + f.string(), false);
  const auto j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  for (const auto& e : j) EXPECT_EQ(e["errors"], 0) << e.dump(1);
}

// One triangle whose vertex i moves by (k, i, -k) / 8 in frame k.
struct Run {
  std::vector<std::array<std::uint32_t, 3>> F{{0, 1, 2}};
  std::vector<Eigen::Vector3f> ref{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<Eigen::Vector3f> frame(int k) const {
    std::vector<Eigen::Vector3f> x = ref;
    for (int i = 0; i < 3; ++i) x[i] += Eigen::Vector3f(k / 8.0f, i / 8.0f, -k / 8.0f);
    return x;
  }
};

fs::path write_run(const std::string& name, int reserved, int max_frames, const std::vector<double>& times) {
  const fs::path d = rf::test::fresh_temp_dir("rodforge_gltf_writer_test", name);
  const Run run;
  {
    GltfAnimationWriter w(d / "a.glb", {"tri"}, {&run.F}, {run.ref}, reserved);
    for (std::size_t k = 0; k < times.size(); ++k) w.add_frame(times[k], {run.frame(static_cast<int>(k))});
    w.finish(max_frames, 1.0);
  }
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "a.glb");  // no temporary left
  return d / "a.glb";
}

// Targets of the mesh hold frames `frames` exactly (displacements from the reference).
void expect_targets(const fs::path& f, const std::vector<int>& frames) {
  const Glb g = read_glb(f);
  const auto& targets = g.doc["meshes"][0]["primitives"][0]["targets"];
  ASSERT_EQ(targets.size(), frames.size());
  const Run run;
  for (std::size_t j = 0; j < frames.size(); ++j) {
    EXPECT_EQ(g.doc["meshes"][0]["extras"]["targetNames"][j], "frame " + std::to_string(frames[j]));
    const std::vector<float> d = accessor_floats(g, targets[j]["POSITION"].get<int>());
    const auto x = run.frame(frames[j]);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(d[3 * i + c], x[i][c] - run.ref[i][c]) << j << " " << i << " " << c;
  }
  const std::vector<float> base = accessor_floats(g, g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>());
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(base[3 * i + c], run.ref[i][c]);
}

}  // namespace

TEST(GltfAnimation, EveryFrameKeptIsWrittenInPlace) {
  const fs::path f = write_run("in_place", 250, 250, {0, 0.25, 0.5, 0.75, 1.0});
  expect_targets(f, {0, 1, 2, 3, 4});
  expect_valid(f);
}

TEST(GltfAnimation, MoreFramesThanReservedAreSubsampledAndCopied) {
  const fs::path f = write_run("copied", 3, 3, {0, 1, 2, 3, 4, 5, 6});
  expect_targets(f, {0, 3, 6});
  expect_valid(f);
}

TEST(GltfAnimation, FramesWithRepeatedTimesAreLeftOut) {
  const fs::path f = write_run("repeated", 250, 250, {0, 0.5, 0.5, 1.0});
  expect_targets(f, {0, 1, 3});
  expect_valid(f);
}
