// tests/common/utf8_test.cpp — the text-encoding rule (common/utf8.hpp): what counts as UTF-8, and how names
// from CAD files are mended. Byte sequences from the Unicode Standard, table 3-7, and Markus Kuhn's
// UTF-8 decoder stress test (overlong forms, surrogates, the end of the code space).
#include "common/utf8.hpp"

#include <gtest/gtest.h>

#include "common/diagnostics.hpp"

namespace rf {
namespace {

TEST(Utf8, WellFormedSequencesPass) {
  for (const char* ok : {"", "plain ascii", "Café", "λ = 0.5", "€", "\xF0\x9F\xA4\x96" /* U+1F916 */,
                         "\xEF\xBF\xBF" /* U+FFFF */, "\xF4\x8F\xBF\xBF" /* U+10FFFF */, "\xED\x9F\xBF" /* U+D7FF */})
    EXPECT_FALSE(first_invalid_utf8(ok).has_value()) << ok;
}

TEST(Utf8, IllFormedSequencesAreFoundAtTheirFirstByte) {
  struct Case {
    std::string text;
    size_t at;
  };
  for (const Case& c : std::initializer_list<Case>{{"Caf\xE9", 3},                 // Latin-1 é
                                                   {"ab\xC3", 2},                  // cut short at the end
                                                   {"\xC3(", 0},                   // no continuation byte
                                                   {"x\x80", 1},                   // a lone continuation byte
                                                   {"\xC0\xAF", 0},                // overlong '/'
                                                   {"\xE0\x80\xAF", 0},            // overlong, three bytes
                                                   {"\xF0\x80\x80\xAF", 0},        // overlong, four bytes
                                                   {"ok\xED\xA0\x80", 2},          // U+D800, a surrogate
                                                   {"\xF4\x90\x80\x80", 0},        // U+110000, past the end
                                                   {"\xF5\x80\x80\x80", 0},        // a lead byte never used
                                                   {"\xFF", 0}}) {
    const std::optional<size_t> at = first_invalid_utf8(c.text);
    ASSERT_TRUE(at.has_value()) << c.text;
    EXPECT_EQ(*at, c.at) << c.text;
  }
}

TEST(Utf8, ProblemNamesTheByte) {
  EXPECT_EQ(utf8_problem("Caf\xE9", 3), "the byte 0xE9 is not UTF-8 (text saved as Latin-1 or Windows-1252?)");
}

TEST(Utf8, CadNamesAreReadAsWindows1252WhereTheyAreNotUtf8) {
  EXPECT_EQ(to_valid_utf8("Caf\xE9"), "Café");                     // Latin-1 range
  EXPECT_EQ(to_valid_utf8("\x80 5"), "€ 5");                      // Windows-1252's own 0x80-0x9F
  EXPECT_EQ(to_valid_utf8("a\x81z"), "a\xEF\xBF\xBDz");            // undefined there: U+FFFD
  EXPECT_EQ(to_valid_utf8("Café \xE9t\xE9"), "Café été");          // valid sequences are kept as they are
  EXPECT_EQ(to_valid_utf8("unchanged"), "unchanged");
  for (const char* bad : {"\xC0\xAF", "\xED\xA0\x80", "\xFF\xFE", "ab\xC3"})
    EXPECT_FALSE(first_invalid_utf8(to_valid_utf8(bad)).has_value()) << bad;
}

TEST(SourceLocAt, CountsLinesAndByteColumns) {
  const std::string text = "first\nsecond line\n\nx";
  EXPECT_EQ(source_loc_at("f.yaml", text, 0).str(), "f.yaml:1:1");
  EXPECT_EQ(source_loc_at("f.yaml", text, 4).str(), "f.yaml:1:5");
  EXPECT_EQ(source_loc_at("f.yaml", text, 6).str(), "f.yaml:2:1");
  EXPECT_EQ(source_loc_at("f.yaml", text, 13).str(), "f.yaml:2:8");
  EXPECT_EQ(source_loc_at("f.yaml", text, 19).str(), "f.yaml:4:1");
  EXPECT_EQ(source_loc_at("f.yaml", text, 500).str(), "f.yaml:4:2");  // past the end: the end
}

}  // namespace
}  // namespace rf
