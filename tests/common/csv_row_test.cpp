// tests/common/csv_row_test.cpp — split_csv_row against RFC 4180's examples and rodforge's own tables.
#include "common/csv_row.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using ::testing::ElementsAre;

TEST(CsvRow, FieldsAreSplitAtCommasAndEveryEmptyOneCounts) {
  EXPECT_THAT(rf::split_csv_row("a,b,c"), ElementsAre("a", "b", "c"));
  EXPECT_THAT(rf::split_csv_row(""), ElementsAre(""));
  EXPECT_THAT(rf::split_csv_row(",x,"), ElementsAre("", "x", ""));
  EXPECT_THAT(rf::split_csv_row("1,2,,,,"), ElementsAre("1", "2", "", "", "", ""));  // four empty fibre cells
  EXPECT_THAT(rf::split_csv_row("step,time\r"), ElementsAre("step", "time"));        // a CRLF file
}

// RFC 4180 §2, items 5-7: fields in double quotes, with commas and doubled quotes in them.
TEST(CsvRow, QuotedFieldsAreTakenWithoutTheirQuotes) {
  EXPECT_THAT(rf::split_csv_row("\"aaa\",\"bbb\",\"ccc\""), ElementsAre("aaa", "bbb", "ccc"));
  EXPECT_THAT(rf::split_csv_row("d001,\"tip = 0.3; \"\"wall\"\" too thin, 1.5 mm\",x"),
              ElementsAre("d001", "tip = 0.3; \"wall\" too thin, 1.5 mm", "x"));
  EXPECT_THAT(rf::split_csv_row("\"\",a"), ElementsAre("", "a"));
  EXPECT_THAT(rf::split_csv_row("5\"x,y"), ElementsAre("5\"x", "y"));  // a quote inside an unquoted field is text
}

}  // namespace
