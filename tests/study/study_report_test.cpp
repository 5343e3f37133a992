// tests/study/study_report_test.cpp — the study report's sensitivity measures (study/study_report.cpp)
// against values worked by hand, the worst-first order, and the report of a run folder written here.
#include "study/study_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/test_utils/process.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(StudyReport, RankCorrelationIsSpearmans) {
  // Monotone, whatever the shape: +1 and -1.
  EXPECT_DOUBLE_EQ(*rf::study::rank_correlation({1, 2, 3, 4, 5}, {1, 8, 27, 64, 125}), 1.0);
  EXPECT_DOUBLE_EQ(*rf::study::rank_correlation({1, 2, 3, 4, 5}, {5, 3, 2, 1, 0}), -1.0);
  // Ranks x: 1..5, y: 2 1 4 3 5; d^2 sum = 4; rho = 1 - 6*4/(5*24) = 0.8 (no ties: Spearman's formula).
  EXPECT_NEAR(*rf::study::rank_correlation({10, 20, 30, 40, 50}, {2, 1, 4, 3, 5}), 0.8, 1e-15);
  // Ties take their mean rank: x ranks 1, 2.5, 2.5, 4; y ranks 1 2 3 4: Pearson of the ranks = 0.9486832980505138.
  EXPECT_NEAR(*rf::study::rank_correlation({1, 2, 2, 3}, {1, 2, 3, 4}), 3.0 / std::sqrt(10.0), 1e-15);
  EXPECT_FALSE(rf::study::rank_correlation({1, 1, 1}, {1, 2, 3}));  // no spread
  EXPECT_FALSE(rf::study::rank_correlation({1, 2}, {1, 2}));        // too few
}

TEST(StudyReport, MainEffectIsTheRangeOfTheLevelMeans) {
  // Levels 1: mean 2, 2: mean 5, 3: mean 3.5 -> effect 3.
  EXPECT_DOUBLE_EQ(*rf::study::main_effect({1, 1, 2, 2, 3, 3}, {1, 3, 4, 6, 3, 4}), 3.0);
  EXPECT_FALSE(rf::study::main_effect({2, 2}, {1, 5}));
}

rf::study::StudySpec two_criteria(const fs::path& dir) {
  std::ofstream(dir / "base.yaml") << "parameters: {k: 1}\n";
  rf::DiagnosticSink sink;
  rf::study::StudySpec s = rf::study::read_study_text(
      "title: \"Report <test>\"\nbase: base.yaml\ndesigns: {grid: {k: [1, 2, 3, 4]}}\ncriteria:\n"
      "  - {name: a, quantity: steps, of: final, min: 10}\n  - {name: b, quantity: load_factor, of: final, max: 1}\n",
      (dir / "study.yaml").string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return s;
}

rf::study::DesignOutcome outcome(const std::string& status, double a, double b) {
  rf::study::DesignOutcome o;
  o.status = status;
  rf::study::CriterionResult ra, rb;
  ra.value = a;
  ra.margin = a - 10;
  ra.passed = *ra.margin >= 0;
  rb.value = b;
  rb.margin = 1 - b;
  rb.passed = *rb.margin >= 0;
  o.evaluation.criteria = {ra, rb};
  return o;
}

TEST(StudyReport, DesignsAreOrderedWorstFirstAndTheReportHasEveryPart) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_study_report_test", "report");
  const rf::study::StudySpec s = two_criteria(dir);
  std::vector<rf::study::DesignOutcome> outcomes = {outcome("passed", 12, 0.5), outcome("failed", 9, 0.5),
                                                    outcome("failed", 12, 1.5), outcome("error", 0, 0)};
  outcomes[3].evaluation.criteria.clear();
  // d004 did not run; d003 misses b by 50 % of its requirement, d002 misses a by 10 %; d001 passes.
  EXPECT_EQ(rf::study::worst_first(s, outcomes), (std::vector<size_t>{3, 2, 1, 0}));

  // d002's run: a beam of three nodes bent from the x axis.
  fs::create_directories(dir / "designs" / "d002" / "tables");
  std::ofstream(dir / "designs" / "d002" / "tables" / "nodes.csv")
      << "step,time,node,x,y,z,qw,qx,qy,qz\n0,0,arm.0,0,0,0,1,0,0,0\n0,0,arm.1,0.5,0,0,1,0,0,0\n0,0,arm.2,1,0,0,1,0,0,"
         "0\n"
         "1,1,arm.0,0,0,0,1,0,0,0\n1,1,arm.1,0.45,0,-0.2,1,0,0,0\n1,1,arm.2,0.8,0,-0.5,1,0,0,0\n";
  const std::string html = rf::study::study_report_html(s, outcomes, dir);
  EXPECT_THAT(html, HasSubstr("<title>Report &lt;test&gt;</title>"));
  EXPECT_THAT(html, HasSubstr("4 designs (grid), 1 error, 2 failed, 1 passed"));
  // The table, worst first: d004 before d003 before d002 before d001.
  const size_t d4 = html.find(">d004<"), d3 = html.find(">d003<"), d2 = html.find(">d002<"), d1 = html.find(">d001<");
  ASSERT_NE(d1, std::string::npos);
  EXPECT_LT(d4, d3);
  EXPECT_LT(d3, d2);
  EXPECT_LT(d2, d1);
  EXPECT_THAT(html, HasSubstr("Main effects"));
  EXPECT_THAT(html, HasSubstr("<svg"));                // parallel coordinates
  EXPECT_THAT(html, HasSubstr("d002 (failed)"));       // its deformed shape, the only run with nodes
  EXPECT_EQ(html.find("<script"), std::string::npos);  // offline: no script
}

}  // namespace
