// tests/importer/check_ply_test.cpp — PLY files that would make assimp loop or run past its data are refused with
// a message naming the file and line; well-formed ASCII and binary PLY (both byte orders) pass.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "importer/check_ply.hpp"
#include "importer/import_assembly.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::importer {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;

const std::string kVertexFaceHeader =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string ascii_triangle() { return "ply\nformat ascii 1.0\n" + kVertexFaceHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"; }

// One triangle in binary PLY; `face_count` is the list length written for the face (3 for a valid file).
std::string binary_triangle(bool big_endian, uint8_t face_count = 3) {
  std::string s = std::string("ply\nformat binary_") + (big_endian ? "big" : "little") + "_endian 1.0\n" +
                  kVertexFaceHeader;
  auto put = [&](const void* p, int n) {
    const auto* b = static_cast<const char*>(p);
    for (int k = 0; k < n; ++k) s += b[big_endian ? n - 1 - k : k];  // the host is little-endian
  };
  const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (const auto& v : xyz)
    for (float c : v) put(&c, 4);
  s += static_cast<char>(face_count);
  for (int32_t i = 0; i < 3; ++i) put(&i, 4);
  return s;
}

// The diagnostics of check_ply, or "" when it accepts the bytes.
std::string problems(const std::string& bytes) {
  DiagnosticSink sink;
  const bool ok = check_ply(bytes.data(), bytes.size(), "t.ply", sink);
  EXPECT_EQ(ok, !sink.has_errors());
  return sink.format_all();
}

TEST(CheckPly, WellFormedFilesPass) {
  EXPECT_EQ(problems(ascii_triangle()), "");
  EXPECT_EQ(problems(binary_triangle(false)), "");
  EXPECT_EQ(problems(binary_triangle(true)), "");
  // Windows line ends, comments and obj_info before the elements, one blank line inside the header
  std::string crlf = "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info none\r\n" + kVertexFaceHeader +
                     "0 0 0\n1 0 0\n\n0 1 0\n3 0 1 2";
  EXPECT_EQ(problems(crlf), "");
}

TEST(CheckPly, RecognisesWhatAssimpTakesForPly) {
  for (const std::string s : {"ply\n", "PLY\r\n", "\nply\n", "Ply"}) EXPECT_TRUE(looks_like_ply(s.data(), s.size())) << s;
  for (const std::string s : {"", "pl", "solid ply", " ply\n"}) EXPECT_FALSE(looks_like_ply(s.data(), s.size())) << s;
}

// assimp 5.2.5 reads header lines until one starts with "end_header" and ignores the end of the file while
// doing so: each of these hung it (the first is the shape of the fuzzer's find).
TEST(CheckPly, HeaderWithoutEndHeaderIsRefused) {
  for (const std::string s : {std::string("ply\nformat ascii 1.0\n"), std::string("ply\nformat ascii 1.0\nelement vertex 1\n"),
                              std::string("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"),
                              std::string("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nxend_header\n1\n")})
    EXPECT_THAT(problems(s), ContainsRegex("^t\\.ply:[0-9]+: error: PLY header: (no 'end_header' line|unknown keyword)")) << s;
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex 1\n"), HasSubstr("no 'end_header' line"));
}

TEST(CheckPly, HeaderMistakesNameTheLine) {
  EXPECT_THAT(problems("ply\nformat ebcdic 1.0\nend_header\n"), HasSubstr("t.ply:2: error: PLY header: unknown format 'ebcdic'"));
  EXPECT_THAT(problems("ply\nelement vertex 1\nend_header\n"), HasSubstr("t.ply:2: error: PLY header: the second line must be"));
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex -4\nend_header\n"),
              HasSubstr("t.ply:3: error: PLY header: element 'vertex' count '-4' is not a whole number"));
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex 4294967296\nend_header\n"), HasSubstr("t.ply:3: error"));
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n1\n"),
              HasSubstr("t.ply:4: error: PLY header: property type 'flaot' is not one of"));
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar vertex_indices\nend_header\n0\n"),
              HasSubstr("t.ply:4: error: PLY header: 'property list' needs"));
  // a comment ends assimp's property list: the later properties would be dropped and the body misread
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\ncomment y follows\n"
                       "property float y\nend_header\n1 2\n"),
              HasSubstr("t.ply:6: error: PLY header: 'property' not right after its element's line"));
  // assimp reads no instances of an element it does not know, so their lines would become vertices
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement camera 1\nproperty float f\n" + kVertexFaceHeader +
                       "35\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              HasSubstr("t.ply:3: error: PLY header: element 'camera' is not one assimp reads"));
}

TEST(CheckPly, AsciiBodyShorterThanItsCountsIsRefused) {
  // 4e9 vertices on one line: assimp would loop 4e9 times reading past the end of the file
  EXPECT_THAT(problems("ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n1\n"),
              HasSubstr("t.ply: error: PLY body ends before element 'vertex' (header line 3) instance 2 of 4000000000"));
  // a face whose list length runs past its line: assimp would parse 4e9 values and allocate for all of them
  std::string huge_list = ascii_triangle();
  huge_list.replace(huge_list.rfind("3 0 1 2"), 7, "4000000000 0 1 2");
  EXPECT_THAT(problems(huge_list), HasSubstr("t.ply:13: error: PLY element 'face' (header line 7) instance 1 of 1 has 4 "
                                             "values, fewer than its properties need"));
  std::string bad_length = ascii_triangle();
  bad_length.replace(bad_length.rfind("3 0 1 2"), 7, "x 0 1 2");
  EXPECT_THAT(problems(bad_length), HasSubstr("t.ply:13: error: PLY element 'face' (header line 7) instance 1 of 1: list "
                                              "length 'x' is not a whole number"));
}

TEST(CheckPly, BinaryBodyShorterThanItsCountsIsRefused) {
  for (bool big : {false, true}) {
    const std::string ok = binary_triangle(big);
    for (size_t cut : {size_t{1}, size_t{12}, size_t{13}, size_t{12 + 1 + 12 + 1}}) {
      EXPECT_THAT(problems(ok.substr(0, ok.size() - cut)), HasSubstr("t.ply: error: PLY binary body ends inside element"))
          << "cut " << cut;
    }
    EXPECT_THAT(problems(binary_triangle(big, 250)),
                HasSubstr("PLY binary body ends inside element 'face' (header line 7) instance 1 of 1"));
  }
  std::string many = binary_triangle(false);
  many.replace(many.find("vertex 3"), 8, "vertex 3000000000");
  EXPECT_THAT(problems(many), HasSubstr("ends inside element 'vertex' (header line 3) instance 5 of 3000000000"));
  const std::string empty_elements = "ply\nformat binary_little_endian 1.0\nelement edge 4000000000\nend_header\n";
  EXPECT_THAT(problems(empty_elements),
              HasSubstr("t.ply:3: error: PLY element 'edge' has no properties but 4000000000 instances"));
  std::string negative = binary_triangle(false);
  negative.replace(negative.find("list uchar"), 10, "list char ");
  negative[negative.size() - 13] = static_cast<char>(-3);
  EXPECT_THAT(problems(negative), HasSubstr("instance 1 of 1: negative list length"));
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The input fuzz/fuzz_mesh_import found hanging assimp (a mangled tests/importer/data/tetra.ply whose
// "end_header" only survives inside another line), fed the way the fuzzer feeds it: the first byte picks the
// format hint (0: let assimp detect it).
TEST(CheckPly, FuzzerFindIsRefusedThroughTheImporter) {
  const std::string bytes = read_bytes(rf::test::source_path("tests/importer/data/fuzz_timeout_ply_no_end_header.bin").string());
  ASSERT_GT(bytes.size(), 1u);
  ASSERT_EQ(bytes[0], '\0');
  DiagnosticSink sink;
  const Assembly a = import_mesh_from_memory(bytes.data() + 1, bytes.size() - 1, "", "fuzz-input", {}, sink);
  EXPECT_TRUE(a.parts.empty());
  EXPECT_THAT(sink.format_all(), HasSubstr("fuzz-input:6: error: PLY header: unknown keyword 'properx_indices"));
}

}  // namespace
}  // namespace rf::importer
