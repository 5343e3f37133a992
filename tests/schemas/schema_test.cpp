// tests/schemas/schema_test.cpp — schemas/model.schema.json against the C++ reader, through an independent
// validator (ajv's JSON Schema draft 2020-12, tools/validate_model_schema.js): every sample is valid for
// both, and for a set of small files the two agree on valid and invalid, so they cannot drift apart. And
// schemas/study.schema.json: the sample studies are valid, and small files with a mistake are not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/test_utils/process.hpp"
#include "tests/test_utils/tools.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = rf::test::source_dir();
using rf::test::kNode;

#define REQUIRE_AJV() REQUIRE_TOOL(rf::test::have_ajv(), "node and tools/node_modules/ajv")

rf::test::ProcessResult ajv(const std::string& files, const std::string& schema = "model") {
  return rf::test::run_command(kNode + " " + (kSource / "tools/validate_model_schema.js").string() + " " +
                               (kSource / "schemas" / (schema + ".schema.json")).string() + " " + files);
}

// A study file (docs/studies.md): one with a top-level `designs` key, which no model or project file has.
bool is_study(const fs::path& file) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("designs:", 0) == 0) return true;
  return false;
}

}  // namespace

TEST(Schema, EverySampleIsValidForTheIndependentValidator) {
  REQUIRE_AJV();
  // Project files (samples/*/project.yaml, and the studies' base projects: the other files of samples/studies)
  // against the project schema, every other sample but the studies (StudySchema, below) against the model's.
  std::string models, projects;
  int n_models = 0, n_projects = 0;
  for (const auto& e : fs::recursive_directory_iterator(kSource / "samples"))
    if (e.path().extension() == ".yaml" && !is_study(e.path())) {
      if (e.path().filename() == "project.yaml" || e.path().parent_path() == kSource / "samples/studies")
        projects += " " + e.path().string(), ++n_projects;
      else
        models += " " + e.path().string(), ++n_models;
    }
  ASSERT_GT(n_models, 10);
  ASSERT_GE(n_projects, 1);
  const auto r = ajv(models);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), n_models) << r.output;
  const auto p = ajv(projects, "project");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_EQ(std::count(p.output.begin(), p.output.end(), '\n'), n_projects) << p.output;
}

TEST(Schema, SchemaAndReaderAgreeOnValidAndInvalidFiles) {
  REQUIRE_AJV();
  const std::string beam = "beams:\n  - {name: arm, start: [0, 0, 0], end: [1, 0, 0], elements: 2, "
                           "section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1, mass_per_length: 1, "
                           "rotary_inertia: [1, 1, 1]}}\n";
  const std::string body = "rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01]}\n";
  const std::string dyn = "analysis: {type: dynamic, duration: 1, step: 0.01}\n";
  struct Case {
    std::string name, yaml;
    bool valid;
  } cases[] = {
      {"plain", beam, true},
      {"unknown_top_key", beam + "load: []\n", false},
      {"driven_joint", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                              "motion: {type: bang_bang, from: 0, to: 0.5, end: 1}}]\n" + dyn, true},
      {"sea_joint", body + "joints: [{name: j, type: prismatic, a: ground, b: disc, stiffness: 10, damping: 5, "
                           "motion: {type: trapezoid, to: 0.5, end: 1, accel_fraction: 0.25}}]\n" + dyn, true},
      {"force_joint", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                             "force: {type: spline, points: [[0, 0], [0.5, 1], [1, 0]], ends: natural}}]\n" + dyn, true},
      {"table_profile", beam + "supports: [{point: arm.start}]\nloads: [{type: force, point: arm.end, value: [0, 0, 1], "
                               "profile: {type: table, points: [[0, 0], [1, 1]], interpolation: cubic}}]\n" + dyn, true},
      {"polynomial_order", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                                  "motion: {type: polynomial, order: 7, end: 1}}]\n" + dyn, true},
      {"unknown_profile_type", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                                      "motion: {type: bangbang, end: 1}}]\n" + dyn, false},
      {"unknown_profile_key", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                                     "motion: {type: ramp, end: 1, stop: 2}}]\n" + dyn, false},
      {"bad_order", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                           "motion: {type: polynomial, order: 4, end: 1}}]\n" + dyn, false},
      {"accel_fraction_too_big", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                                        "motion: {type: trapezoid, end: 1, accel_fraction: 0.6}}]\n" + dyn, false},
      {"initial_state", beam + "supports: [{point: arm.start}]\nanalysis: {type: dynamic, duration: 1, step: 0.01, "
                               "initial_state: static, error_tolerance: 1.0e-6}\n", true},
      {"initial_state_typo", beam + "analysis: {type: dynamic, duration: 1, step: 0.01, initial_state: statik}\n", false},
      {"negative_error_tolerance", beam + "analysis: {type: dynamic, duration: 1, step: 0.01, error_tolerance: -1}\n",
       false},
      {"knot_not_a_pair", body + "joints: [{name: j, type: revolute, a: ground, b: disc, "
                                 "motion: {type: table, points: [[0, 0, 1], [1, 1]]}}]\n" + dyn, false},
      // surfaces: the mesh files exist (bar.stl is written next to the cases below)
      {"surface_on_beam", beam + body + "surfaces: [{name: skin, mesh: bar.stl, beam: arm}, {name: shell, mesh: bar.stl, body: disc}]\n", true},
      {"surface_beam_and_body", beam + body + "surfaces: [{name: skin, mesh: bar.stl, beam: arm, body: disc}]\n", false},
      {"surface_neither", beam + "surfaces: [{name: skin, mesh: bar.stl}]\n", false},
      {"surface_unknown_key", beam + "surfaces: [{name: skin, mesh: bar.stl, beam: arm, rigid: true}]\n", false},
      {"surface_no_mesh", beam + "surfaces: [{name: skin, beam: arm}]\n", false},
  };
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_schema_test", "agree");
  std::ofstream(dir / "bar.stl") << "solid bar\nendsolid bar\n";
  std::string files;
  for (const Case& c : cases) {
    std::ofstream(dir / (c.name + ".yaml")) << c.yaml;
    files += " " + (dir / (c.name + ".yaml")).string();
  }
  // One validator run for all files (node starts slowly): each file's lines start with its path.
  const auto schema = ajv(files);
  for (const Case& c : cases) {
    const std::string f = (dir / (c.name + ".yaml")).string();
    const bool schema_valid = schema.output.find(f + ": valid\n") != std::string::npos;
    const auto reader = rf::test::run_rodforge("validate " + f);
    EXPECT_EQ(schema_valid, c.valid) << c.name << " (ajv)\n" << schema.output;
    EXPECT_EQ(reader.exit_code == 0, c.valid) << c.name << " (rodforge validate)\n" << reader.output;
  }
}

TEST(StudySchema, SamplesAreValidAndMistakesAreNot) {
  REQUIRE_AJV();
  // Every study of samples/studies (the folder's other files are their base projects: see above).
  const fs::path samples = kSource / "samples/studies";
  ASSERT_TRUE(fs::is_directory(samples)) << samples;
  std::string studies;
  int n_studies = 0;
  for (const auto& e : fs::directory_iterator(samples))
    if (e.path().extension() == ".yaml" && is_study(e.path())) studies += " " + e.path().string(), ++n_studies;
  ASSERT_GE(n_studies, 1) << "no study file in " << samples;
  const auto r = ajv(studies, "study");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), n_studies) << r.output;

  // Small files, valid ones and ones a mistake away from them.
  const std::string base = "base: project.yaml\n";
  const std::string grid = "designs: {grid: {wall: [1.5, 2], pressure: {from: 20e3, to: 80e3, count: 4}}}\n";
  const std::string measure = "{name: tip_uz, point: finger.end, quantity: uz, of: final, min: 0}";
  struct Case {
    std::string name, yaml;
    bool valid;
  } cases[] = {
      {"grid", base + grid + "criteria: [" + measure + ", {name: tip_mm, expression: 'tip_uz * 1e3', max: 5}]\n", true},
      {"table", base + "set: {pressure: 5e4}\ntimeout: 60\ndesigns: {table: [{wall: 1.5}, {wall: 2}]}\n", true},
      {"table_file", base + "designs: {table: designs.csv}\n", true},
      {"sample",
       base + "designs: {sample: {method: latin_hypercube, count: 8, seed: 3, "
              "parameters: {wall: {min: 1, max: 3}, pressure: {min: 1e4, max: 1e5, log: true}}}}\n",
       true},
      {"element", base + grid + "criteria: [{name: n, beam: finger, element: 0, quantity: N, of: max_abs}]\n", true},
      {"unknown_top_key", base + grid + "criterion: [" + measure + "]\n", false},
      {"grid_and_table", base + "designs: {grid: {wall: [1.5, 2]}, table: [{wall: 1.5}]}\n", false},
      {"expression_and_quantity", base + grid + "criteria: [{name: a, expression: '1', quantity: steps, of: final}]\n",
       false},
      {"sample_without_count",
       base + "designs: {sample: {method: latin_hypercube, parameters: {wall: {min: 1, max: 3}}}}\n", false},
      {"point_and_beam",
       base + grid + "criteria: [{name: a, point: finger.end, beam: finger, quantity: uz, of: max}]\n", false},
      {"quantity_without_of", base + grid + "criteria: [{name: a, point: finger.end, quantity: uz}]\n", false},
  };
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_schema_test", "studies");
  std::string files;
  for (const Case& c : cases) {
    std::ofstream(dir / (c.name + ".yaml")) << c.yaml;
    files += " " + (dir / (c.name + ".yaml")).string();
  }
  const auto schema = ajv(files, "study");
  for (const Case& c : cases) {
    const std::string f = (dir / (c.name + ".yaml")).string();
    EXPECT_EQ(schema.output.find(f + ": valid\n") != std::string::npos, c.valid) << c.name << "\n" << schema.output;
  }
}
