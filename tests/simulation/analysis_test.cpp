// tests/simulation/analysis_test.cpp — the library's in-memory analyses (include/rodforge/analysis.hpp): the modes
// and the linear model of a file against the files `rodforge run` writes for it (tables/modes.csv,
// mode_shapes.csv, linear/*.mtx), and the errors of a file of another analysis.
#include "rodforge/analysis.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_utils/paths.hpp"

namespace {

namespace fs = std::filesystem;

// `rodforge run FILE -o DIR/out --outputs csv`, into a fresh DIR; returns DIR/out.
fs::path cli_analysis_run(const std::string& name, const std::string& model) {
  const fs::path d = fs::temp_directory_path() / ("rf_analysis_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string cmd =
      rf::test::rodforge_exe() + " run " + model + " -o " + (d / "out").string() + " --outputs csv > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return d / "out";
}

// A Matrix Market "coordinate real general" file (1-based) as a dense row-major matrix.
rodforge::Matrix read_matrix_market(const fs::path& f) {
  std::ifstream in(f);
  EXPECT_TRUE(in) << f;
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '%') {
  }
  std::istringstream size(line);
  rodforge::Matrix m;
  long entries = 0;
  size >> m.rows >> m.cols >> entries;
  m.data.assign(static_cast<size_t>(m.rows) * m.cols, 0.0);
  for (long k = 0; k < entries; ++k) {
    int i = 0, j = 0;
    double v = 0.0;
    in >> i >> j >> v;
    m.data[static_cast<size_t>(i - 1) * m.cols + (j - 1)] = v;
  }
  return m;
}

void expect_matrix_near(const rodforge::Matrix& a, const rodforge::Matrix& b, const std::string& what) {
  ASSERT_EQ(a.rows, b.rows) << what;
  ASSERT_EQ(a.cols, b.cols) << what;
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < a.cols; ++j) EXPECT_NEAR(a(i, j), b(i, j), 1e-12) << what << "(" << i << ", " << j << ")";
}

// A column of a CSV table with a header, as numbers.
std::vector<double> csv_column(const fs::path& f, const std::string& column) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  const size_t col = std::find(names.begin(), names.end(), column) - names.begin();
  EXPECT_LT(col, names.size()) << column << " in " << f;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (col < cells.size()) out.push_back(std::stod(cells[col]));
  }
  return out;
}

TEST(SimulationAnalysis, LinearModelAsTheCliWritesIt) {
  const std::string model = rf::test::source_path("samples/benchmarks/pendulum_linearize.yaml").string();
  const fs::path out = cli_analysis_run("linear", model);
  const rodforge::LinearModel lm = rodforge::linearize(model);
  EXPECT_EQ(lm.about, "static");
  ASSERT_TRUE(lm.first_order);
  const fs::path dir = out / "linear";
  expect_matrix_near(lm.A, read_matrix_market(dir / "A.mtx"), "A");
  expect_matrix_near(lm.B, read_matrix_market(dir / "B.mtx"), "B");
  expect_matrix_near(lm.C, read_matrix_market(dir / "C.mtx"), "C");
  expect_matrix_near(lm.D, read_matrix_market(dir / "D.mtx"), "D");
  expect_matrix_near(lm.M, read_matrix_market(dir / "M.mtx"), "M");
  expect_matrix_near(lm.Dmp, read_matrix_market(dir / "Dmp.mtx"), "Dmp");
  expect_matrix_near(lm.K, read_matrix_market(dir / "K.mtx"), "K");
  expect_matrix_near(lm.Bu, read_matrix_market(dir / "Bu.mtx"), "Bu");
  expect_matrix_near(lm.Cz, read_matrix_market(dir / "Cz.mtx"), "Cz");
  expect_matrix_near(lm.Cv, read_matrix_market(dir / "Cv.mtx"), "Cv");
  // One coordinate (the hinge angle), two inputs, five output rows (the bob's x, y, z, q and q_dot).
  EXPECT_EQ(lm.A.rows, 2);
  EXPECT_EQ(lm.state_names.size(), 2u);
  EXPECT_EQ(lm.input_names.size(), 2u);
  EXPECT_EQ(lm.output_names.size(), 5u);
  EXPECT_EQ(lm.output_units.size(), 5u);
  // The pendulum on its spring about the hanging equilibrium: A's lower row is -K / M, -Dmp / M.
  EXPECT_NEAR(lm.A(1, 0), -lm.K(0, 0) / lm.M(0, 0), 1e-12 * std::abs(lm.A(1, 0)));
  EXPECT_NEAR(lm.A(1, 1), -lm.Dmp(0, 0) / lm.M(0, 0), 1e-12 * std::abs(lm.A(1, 1)));
  fs::remove_all(out.parent_path());
}

TEST(SimulationAnalysis, ModesAsTheCliWritesThem) {
  const std::string model = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  const fs::path out = cli_analysis_run("modes", model);
  const rodforge::Modes r = rodforge::modes(model);
  const std::vector<double> f = csv_column(out / "tables" / "modes.csv", "frequency");
  ASSERT_EQ(f.size(), 6u);
  ASSERT_EQ(r.frequencies.size(), f.size());
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(r.frequencies[i], f[i], 1e-12 * f[i]) << "mode " << i + 1;
  EXPECT_EQ(r.kinds[0], "regular");
  const size_t n = r.node_names.size();
  ASSERT_EQ(r.shapes.size(), f.size() * n * 6);
  const char* const components[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int k = 0; k < 6; ++k) {
    const std::vector<double> u = csv_column(out / "tables" / "mode_shapes.csv", components[k]);
    ASSERT_EQ(u.size(), f.size() * n);
    for (size_t row = 0; row < u.size(); ++row) EXPECT_NEAR(r.shapes[row * 6 + k], u[row], 1e-12) << row;
  }
  fs::remove_all(out.parent_path());
}

TEST(SimulationAnalysis, AFileOfAnotherAnalysisIsAnError) {
  const std::string model = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  EXPECT_THAT([&] { rodforge::linearize(model); },
              ::testing::ThrowsMessage<rodforge::Error>(
                  ::testing::HasSubstr("linearize() needs 'analysis: {type: linearize}' (this is a modal analysis)")));
  EXPECT_THROW(rodforge::modes(model, {{"analysis.modes", 1e9}}), rodforge::Error);
}

// samples/benchmarks/cantilever_modes.yaml and pendulum_linearize.yaml built in code.
rodforge::Document cantilever_modes_document() {
  using rodforge::Document;
  Document doc;
  doc["materials"]["steel"] = Document::map({{"E", 2.1e11}, {"nu", 0.3}, {"density", 7850}});
  doc["beams"] = Document::list({Document::map(
      {{"name", "bar"},
       {"start", {0, 0, 0}},
       {"end", {1, 0, 0}},
       {"elements", 40},
       {"section",
        Document::map({{"material", "steel"},
                       {"shape", Document::map({{"type", "rectangle"}, {"width", 0.01}, {"height", 0.01}})}})}})});
  doc["supports"] = Document::list({Document::map({{"point", "bar.start"}, {"type", "clamp"}})});
  doc["analysis"] = Document::map({{"type", "modal"}, {"modes", 6}});
  return doc;
}

rodforge::Document pendulum_linearize_document() {
  using rodforge::Document;
  Document doc;
  doc["rigid_bodies"] = Document::list(
      {Document::map({{"name", "bob"}, {"mass", 2.0}, {"inertia", {0.01, 0.02, 0.03}}, {"position", {0, 0, -0.5}}})});
  doc["joints"] = Document::list({Document::map({{"name", "hinge"},
                                                 {"type", "revolute"},
                                                 {"a", "ground"},
                                                 {"b", "bob"},
                                                 {"position", {0, 0, 0}},
                                                 {"axis", {0, 1, 0}},
                                                 {"stiffness", 3.0},
                                                 {"damping", 0.2}})});
  doc["loads"] = Document::list({Document::map({{"type", "gravity"}, {"value", {0, 0, -9.81}}})});
  doc["analysis"] = Document::map({{"type", "linearize"},
                                   {"about", "static"},
                                   {"inputs", {Document::map({{"joint", "hinge"}}), Document::map({{"load", 0}})}},
                                   {"outputs",
                                    {Document::map({{"point", "bob"}, {"quantity", "position"}}),
                                     Document::map({{"joint", "hinge"}, {"quantity", "q"}}),
                                     Document::map({{"joint", "hinge"}, {"quantity", "q_dot"}})}}});
  return doc;
}

}  // namespace

TEST(SimulationAnalysis, AModelBuiltInCodeHasTheModesAndLinearModelOfItsFile) {
  const rodforge::Modes file =
      rodforge::modes(rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string());
  const rodforge::Modes built = rodforge::modes(cantilever_modes_document());
  EXPECT_EQ(built.frequencies, file.frequencies);  // the same numbers read from the same text: bit for bit
  EXPECT_EQ(built.shapes, file.shapes);
  EXPECT_EQ(built.kinds, file.kinds);
  EXPECT_EQ(built.node_names, file.node_names);
  const rodforge::LinearModel lf =
      rodforge::linearize(rf::test::source_path("samples/benchmarks/pendulum_linearize.yaml").string());
  const rodforge::LinearModel lb = rodforge::linearize(pendulum_linearize_document());
  ASSERT_TRUE(lb.first_order);
  EXPECT_EQ(lb.A.data, lf.A.data);
  EXPECT_EQ(lb.B.data, lf.B.data);
  EXPECT_EQ(lb.C.data, lf.C.data);
  EXPECT_EQ(lb.state_names, lf.state_names);
  EXPECT_EQ(lb.output_names, lf.output_names);
  EXPECT_EQ(lb.about, "static");
}

TEST(SimulationAnalysis, AModelBuiltInCodeIsNamedByKeyPathInErrors) {
  rodforge::Document doc = cantilever_modes_document();
  doc["analysis"]["modez"] = 3;
  EXPECT_THAT([&] { rodforge::modes(doc); }, ::testing::ThrowsMessage<rodforge::Error>(::testing::HasSubstr(
                                                 "model (built in code): analysis.modez: error: ")));
  EXPECT_THAT(
      [&] { rodforge::linearize(cantilever_modes_document()); },
      ::testing::ThrowsMessage<rodforge::Error>(::testing::HasSubstr(
          "model (built in code): linearize() needs 'analysis: {type: linearize}' (this is a modal analysis)")));
}
