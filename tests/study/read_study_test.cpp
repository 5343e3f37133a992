// tests/study/read_study_test.cpp — study files (study/read_study.cpp, study/make_designs.cpp): the designs
// each form generates, the samples' properties and reproducibility, and every mistake reported at its line
// and column with the nearest name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "study/make_designs.hpp"
#include "study/study_spec.hpp"
#include "tests/test_utils/process.hpp"

namespace {

namespace fs = std::filesystem;
using rf::study::StudySpec;
using ::testing::HasSubstr;

// A base project: only its parameters matter to the study reader (the designs' runs build it).
constexpr char kBase[] = R"(title: base
parameters:
  pressure: 60e3
  wall: 2
  stations: 21
  half: "${pressure / 2}"
geometry:
  - {file: part.stl, unit: mm}
)";

struct Read {
  StudySpec spec;
  std::string messages;
  bool ok = false;
};

Read read(const std::string& study, const std::string& name = "study.yaml") {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_read_study_test", name.substr(0, name.find('.')));
  std::ofstream(dir / "base.yaml") << kBase;
  rf::DiagnosticSink sink;
  Read r;
  r.spec = rf::study::read_study_text(study, (dir / name).string(), sink);
  r.messages = sink.format_all();
  r.ok = !sink.has_errors();
  return r;
}

std::vector<double> column(const StudySpec& s, size_t k) {
  std::vector<double> v;
  for (const auto& d : s.designs) v.push_back(d.values.at(k));
  return v;
}

TEST(ReadStudy, GridIsEveryCombinationTheFirstParameterSlowest) {
  const Read r = read(R"(base: base.yaml
designs:
  grid:
    wall: [1.5, 2]
    pressure: {from: 20e3, to: 80e3, count: 4}
)");
  ASSERT_TRUE(r.ok) << r.messages;
  EXPECT_EQ(r.spec.parameters, (std::vector<std::string>{"wall", "pressure"}));
  ASSERT_EQ(r.spec.designs.size(), 8u);
  EXPECT_EQ(r.spec.designs[0].id, "d001");
  EXPECT_EQ(r.spec.designs[7].id, "d008");
  EXPECT_EQ(column(r.spec, 0), (std::vector<double>{1.5, 1.5, 1.5, 1.5, 2, 2, 2, 2}));
  EXPECT_EQ(column(r.spec, 1), (std::vector<double>{20e3, 40e3, 60e3, 80e3, 20e3, 40e3, 60e3, 80e3}));
  EXPECT_EQ(r.spec.base, (fs::path(r.spec.file).parent_path() / "base.yaml").string());
  EXPECT_THAT(r.spec.base_parameters, ::testing::ElementsAre("pressure", "wall", "stations", "half"));
}

TEST(ReadStudy, LogRangesHitTheirPowersExactly) {
  EXPECT_EQ(rf::study::evenly_spaced(200, 800, 3, true), (std::vector<double>{200, 400, 800}));
  EXPECT_EQ(rf::study::evenly_spaced(1e3, 1e6, 4, true), (std::vector<double>{1e3, 1e4, 1e5, 1e6}));
  EXPECT_EQ(rf::study::evenly_spaced(0, 1, 5, false), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(rf::study::evenly_spaced(3, 9, 1, false), (std::vector<double>{3}));
}

TEST(ReadStudy, TablesInlineAndFromCsvGiveTheirRowsAndIds) {
  const Read inline_table = read(R"(base: base.yaml
set: {stations: 11}
designs:
  table:
    - {pressure: 40e3, wall: 2}
    - {wall: 2.5, pressure: 50e3}
)");
  ASSERT_TRUE(inline_table.ok) << inline_table.messages;
  EXPECT_EQ(inline_table.spec.parameters, (std::vector<std::string>{"pressure", "wall"}));
  EXPECT_EQ(column(inline_table.spec, 1), (std::vector<double>{2, 2.5}));
  ASSERT_EQ(inline_table.spec.fixed.size(), 1u);
  EXPECT_EQ(inline_table.spec.fixed[0], (std::pair<std::string, double>{"stations", 11}));

  const fs::path dir = rf::test::fresh_temp_dir("rodforge_read_study_test", "csv_data");
  std::ofstream(dir / "designs.csv") << "design,wall,pressure\nthin,1.5,40e3\n\nthick, 3 ,40e3\n";
  const Read csv = read("base: base.yaml\ndesigns: {table: " + (dir / "designs.csv").string() + "}\n", "csv.yaml");
  ASSERT_TRUE(csv.ok) << csv.messages;
  ASSERT_EQ(csv.spec.designs.size(), 2u);
  EXPECT_EQ(csv.spec.designs[0].id, "thin");
  EXPECT_EQ(csv.spec.designs[1].id, "thick");
  EXPECT_EQ(column(csv.spec, 0), (std::vector<double>{1.5, 3}));
}

TEST(ReadStudy, LatinHypercubePutsOneDesignInEverySliceAndTheSeedFixesThem) {
  const std::string text = R"(base: base.yaml
designs:
  sample:
    method: latin_hypercube
    count: 50
    seed: 7
    parameters:
      wall: {min: 1, max: 3}
      pressure: {min: 1e3, max: 1e5, log: true}
)";
  const Read a = read(text), b = read(text);
  ASSERT_TRUE(a.ok) << a.messages;
  ASSERT_EQ(a.spec.designs.size(), 50u);
  for (size_t i = 0; i < 50; ++i) EXPECT_EQ(a.spec.designs[i].values, b.spec.designs[i].values);
  std::set<int> wall_slices, pressure_slices;
  for (const auto& d : a.spec.designs) {
    EXPECT_GE(d.values[0], 1.0);
    EXPECT_LT(d.values[0], 3.0);
    EXPECT_GE(d.values[1], 1e3);
    EXPECT_LT(d.values[1], 1e5);
    wall_slices.insert(static_cast<int>(std::floor((d.values[0] - 1.0) / 2.0 * 50)));
    pressure_slices.insert(static_cast<int>(std::floor(std::log10(d.values[1] / 1e3) / 2.0 * 50)));  // log slices
  }
  EXPECT_EQ(wall_slices.size(), 50u);
  EXPECT_EQ(pressure_slices.size(), 50u);

  const Read other_seed = read(std::string(text).replace(text.find("seed: 7"), 7, "seed: 8"));
  ASSERT_TRUE(other_seed.ok) << other_seed.messages;
  EXPECT_NE(other_seed.spec.designs[0].values, a.spec.designs[0].values);
}

TEST(ReadStudy, RandomSampleIsUniformInItsBox) {
  const auto v = rf::study::random_sample({{-1.0, 1.0, false}}, 20000, 1);
  double mean = 0.0, var = 0.0;
  for (const auto& d : v) {
    ASSERT_GE(d[0], -1.0);
    ASSERT_LT(d[0], 1.0);
    mean += d[0] / 20000;
  }
  for (const auto& d : v) var += (d[0] - mean) * (d[0] - mean) / 20000;
  // Uniform on [-1, 1): mean 0 and variance 1/3; 5 standard errors of 20,000 draws are 0.02 and 0.01.
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(var, 1.0 / 3.0, 0.01);
}

TEST(ReadStudy, CriteriaReadTheirMeasuresAndExpressions) {
  const Read r = read(R"(base: base.yaml
designs: {grid: {wall: [1, 2]}}
criteria:
  - {name: tip, point: finger.end, quantity: rotation_angle, of: final, min: 0.4}
  - {name: strain, beam: finger, element: 3, quantity: axial_strain, of: max_abs, max: 0.04}
  - {name: ratio, expression: "tip / strain + half * 0", min: 12, max: 30}
)");
  ASSERT_TRUE(r.ok) << r.messages;
  ASSERT_EQ(r.spec.criteria.size(), 3u);
  EXPECT_EQ(r.spec.criteria[0].measure->item, rf::study::Measure::Item::Point);
  EXPECT_EQ(r.spec.criteria[0].measure->of, "final");
  EXPECT_EQ(*r.spec.criteria[1].measure->element, 3);
  EXPECT_EQ(*r.spec.criteria[0].min, 0.4);
  EXPECT_FALSE(r.spec.criteria[2].measure);
  EXPECT_EQ(*r.spec.criteria[2].max, 30);
}

struct Mistake {
  const char* name;
  const char* study;
  const char* message;  // expected in the messages, with the place
};

class StudyMistake : public ::testing::TestWithParam<Mistake> {};

TEST_P(StudyMistake, IsReportedAtItsPlace) {
  const Read r = read(GetParam().study);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.messages, HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    ReadStudy, StudyMistake,
    ::testing::Values(
        Mistake{"UnknownParameter", "base: base.yaml\ndesigns: {grid: {presure: [1, 2]}}\n",
                "study.yaml:2:18: error: designs: grid: 'presure' is not a parameter of the base project (did you mean "
                "'pressure'?)"},
        Mistake{"UnknownKey", "base: base.yaml\ndesign: {grid: {wall: [1]}}\n",
                "study.yaml:2:1: error: unknown key 'design'"},
        Mistake{"MissingBase", "base: nowhere.yaml\ndesigns: {grid: {wall: [1]}}\n",
                "study.yaml:1:7: error: base: cannot read"},
        Mistake{"TwoForms", "base: base.yaml\ndesigns: {grid: {wall: [1]}, table: [{wall: 2}]}\n",
                "designs: grid, table together; give one of grid, table or sample"},
        Mistake{"RangeBackwards", "base: base.yaml\ndesigns: {grid: {wall: {from: 3, to: 1, count: 3}}}\n",
                "study.yaml:2:31: error: designs: grid: wall: from (3) is greater than to (1)"},
        Mistake{
            "SampleBackwards",
            "base: base.yaml\ndesigns: {sample: {method: random, count: 3, parameters: {wall: {min: 3, max: 1}}}}\n",
            "designs: sample: parameters: wall: min (3) must be less than max (1)"},
        Mistake{"EmptyGrid", "base: base.yaml\ndesigns: {grid: {wall: []}}\n",
                "designs: grid: wall: an empty list of values"},
        Mistake{"EmptyTable", "base: base.yaml\ndesigns: {table: []}\n", "designs: table: an empty list: no designs"},
        Mistake{"DuplicateRows", "base: base.yaml\ndesigns:\n  table:\n    - {wall: 2}\n    - {wall: 2}\n",
                "study.yaml:5:7: error: design d002 has the same values as design d001"},
        Mistake{"RowsDiffer", "base: base.yaml\ndesigns:\n  table:\n    - {wall: 2}\n    - {pressure: 2}\n",
                "every row names the first row's parameters (wall)"},
        Mistake{"SetAndVaried", "base: base.yaml\nset: {wall: 1}\ndesigns: {grid: {wall: [1, 2]}}\n",
                "set: 'wall' is also varied by the designs"},
        Mistake{
            "UnknownQuantity",
            "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: a, point: p, quantity: rotation, of: "
            "max}\n",
            "study.yaml:4:35: error: criteria[0] 'a': quantity: unknown quantity of a point 'rotation' (did you mean "
            "'rotation_angle'?)"},
        Mistake{"MeasureWithoutOf",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: a, point: p, quantity: ux}\n",
                "study.yaml:4:5: error: criteria[0]: missing required key 'of'"},
        Mistake{"TwoItems",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: a, point: p, beam: b, quantity: "
                "ux, of: max}\n",
                "criteria[0] 'a': point, beam together; a measure reads one item"},
        Mistake{"ExpressionUnknownName",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n"
                "  - {name: tip, point: p, quantity: ux, of: max}\n  - {name: b, expression: \"tipp * wall\"}\n",
                "study.yaml:5:27: error: criteria[1] 'b': expression: unknown name 'tipp' (did you mean 'tip'?); it "
                "may use the "
                "criteria above it and the parameters: tip, pressure, wall, stations, half"},
        Mistake{"ExpressionUsesALaterCriterion",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n"
                "  - {name: b, expression: \"tip * 2\"}\n  - {name: tip, point: p, quantity: ux, of: max}\n",
                "unknown name 'tip'"},
        Mistake{"MinAboveMax",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: a, quantity: steps, of: final, "
                "min: 2, max: 1}\n",
                "criteria[0] 'a': min (2) is greater than max (1): no value passes"},
        Mistake{"CriterionNamedAsAParameter",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: stations, quantity: steps, of: "
                "final}\n",
                "name: 'stations' is a parameter or a column of results.csv"},
        Mistake{"ModeAndJoint",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: f, mode: 1, joint: j, "
                "quantity: frequency, of: final}\n",
                "study.yaml:4:15: error: criteria[0] 'f': joint, mode together; a measure reads one item"},
        Mistake{"ModeQuantity",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: f, mode: 1, quantity: "
                "freqency, of: final}\n",
                "criteria[0] 'f': quantity: unknown quantity of a mode 'freqency' (did you mean 'frequency'?)"},
        Mistake{"ModeZero",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: f, mode: 0, quantity: "
                "frequency, of: final}\n",
                "study.yaml:4:21: error: criteria[0]: mode must be >= 1, got 0"},
        Mistake{"ElementWithoutBeam",
                "base: base.yaml\ndesigns: {grid: {wall: [1]}}\ncriteria:\n  - {name: a, point: p, element: 1, "
                "quantity: ux, of: max}\n",
                "study.yaml:4:25: error: criteria[0]: 'element' is not allowed without a beam"},
        Mistake{"CsvFileMissing", "base: base.yaml\ndesigns: {table: bad.csv}\n", "designs: table: cannot read"}),
    [](const ::testing::TestParamInfo<Mistake>& info) { return std::string(info.param.name); });

TEST(ReadStudy, ACsvTableIsCheckedCellByCell) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_read_study_test", "bad_csv_data");
  std::ofstream(dir / "designs.csv") << "wall,pressure\n1.5,40e3\n2,forty\n3\n";
  const Read r = read("base: base.yaml\ndesigns: {table: " + (dir / "designs.csv").string() + "}\n", "badcsv.yaml");
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.messages, HasSubstr("designs.csv:3:1: error: pressure: expected a finite number, got 'forty'"));
  EXPECT_THAT(r.messages, HasSubstr("designs.csv:4:1: error: 1 cells; the header has 2"));
}

TEST(ReadStudy, ABaseWithoutParametersCannotBeVaried) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_read_study_test", "noparams");
  std::ofstream(dir / "plain.yaml") << "title: plain\ngeometry: [{file: a.stl}]\n";
  rf::DiagnosticSink sink;
  rf::study::read_study_text("base: plain.yaml\ndesigns: {grid: {wall: [1]}}\n", (dir / "s.yaml").string(), sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("has no parameters section, so no design can differ from another"));
}

TEST(ReadStudy, AModelFileBaseIsVariedByPathAndItsPathsAreChecked) {
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_read_study_test", "model_base");
  std::ofstream(dir / "model.yaml")
      << "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 4,\n"
         "     section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1, EI2: 1, EI3: 1}}\n"
         "supports:\n  - {point: rod.start, type: clamp}\n"
         "loads:\n  - {type: moment, point: rod.end, value: [0, -1, 0]}\nanalysis: {type: static}\n";
  rf::DiagnosticSink sink;
  const StudySpec s = rf::study::read_study_text(
      "base: model.yaml\nset: {beams.rod.section.EI3: 2}\n"
      "designs: {grid: {beams.rod.section.EI2: [1, 2], loads.0.value.1: [-1, -2]}}\n"
      "criteria:\n  - {name: expected, expression: \"-loads.0.value.1 / beams.rod.section.EI2\"}\n"
      "  - {name: ratio, expression: \"beams.rod.section.EI3 / beams.rod.section.EI2\", max: 2}\n",
      (dir / "s.yaml").string(), sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_TRUE(s.base_is_model);
  EXPECT_THAT(s.parameters, ::testing::ElementsAre("beams.rod.section.EI2", "loads.0.value.1"));
  EXPECT_EQ(s.designs.size(), 4u);
  std::string error;
  const auto values = rf::study::design_parameters(s, s.designs.at(3), error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(values, (std::map<std::string, double>{
                        {"beams.rod.section.EI2", 2}, {"beams.rod.section.EI3", 2}, {"loads.0.value.1", -2}}));

  rf::DiagnosticSink bad;
  rf::study::read_study_text(
      "base: model.yaml\nset: {beams.rod.sectio.EI3: 2}\ndesigns: {grid: {beams.rdo.section.EI2: [1, 2]}}\n"
      "criteria:\n  - {name: e, expression: \"beams.rod.section.EI3 * 2\"}\n",
      (dir / "bad.yaml").string(), bad);
  const std::string m = bad.format_all();
  EXPECT_THAT(m, HasSubstr("bad.yaml:2:7: error: set: 'beams.rod.sectio.EI3' is not a number of the base model: "
                           "'beams.rod' has no 'sectio' (did you mean 'section'?)"));
  EXPECT_THAT(m, HasSubstr("bad.yaml:3:18: error: designs: grid: 'beams.rdo.section.EI2' is not a number of the base "
                           "model: 'beams' has no item 'rdo' (did you mean 'rod'?)"));
  // What a design of a model file gives is what it sets: EI3 is not set here, so no expression may use it.
  EXPECT_THAT(m, HasSubstr("unknown name 'beams.rod.section.EI3'"));
}

}  // namespace
