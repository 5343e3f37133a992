// tests/cli/bad_input_catalogue_test.cpp — the bad-input catalogue: every case a real rodforge process given one
// bad input (model file, project file, mesh, STEP, URDF, profile table, command-line flag) or one fault (a
// file-size limit standing in for a full disk, a folder in use, a signal), asserting its exit code, that the
// message names the file and line:column or the item, and what is left in the output folder.
// docs/errors.md is this table; CatalogueIsDocumented holds the two equal, and
//   RODFORGE_WRITE_ERRORS_MD=/tmp/errors.md build/tests/cli_tests --gtest_filter='Catalogue/*'
// appends its rows, with the messages of the build at hand, to /tmp/errors.md.rows.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "importer/primitive_meshes.hpp"
#include "tests/test_utils/obj_text.hpp"
#include "tests/test_utils/process.hpp"
#include "topology/swept_mesh.hpp"

namespace fs = std::filesystem;

namespace {

// What a case leaves in its output folder D/out.
enum class Left {
  kNoFolder,     // not created: the input was refused before anything was written
  kNoResults,    // created (or there before), but no summary.json and no frames
  kFailedRun,    // summary.json says "failed", with the increments that converged
  kInterrupted,  // summary.json says "interrupted"
  kNotWritten,   // the command has no output folder, or one it could not create
};

struct File {
  std::string name;     // relative to the case's folder
  std::string content;  // "{D}" stands for the case's folder
};

struct Case {
  std::string id;    // area/what, also the case's folder name
  std::string what;  // the bad input, in words (docs/errors.md)
  std::vector<File> files;
  std::string args;  // rodforge's arguments; "{D}" is the case's folder, "{S}" the source tree
  int exit_code;
  std::string message;  // a part of the output that names the file and place, or the item; "{D}" as above
  Left left = Left::kNotWritten;
  std::function<void(const fs::path&)> setup = nullptr;  // a FIFO, a link, an earlier run ...
  std::string shell_prefix = "";                         // e.g. "ulimit -f 100;"
};

// A cantilever of 4 elements under a tip force; cases edit one line of it.
const std::string kModel = R"(title: "catalogue cantilever"
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}
supports:
  - {point: arm.start, type: clamp}
loads:
  - {type: force, point: arm.end, value: [0, 0, -0.1]}
analysis:
  type: static
)";

// kModel with `from` (which must occur) replaced by `to`.
std::string model_with(const std::string& from, const std::string& to, std::string base = kModel) {
  const size_t at = base.find(from);
  if (at == std::string::npos) throw std::logic_error("catalogue: '" + from + "' is not in the base text");
  return base.replace(at, from.size(), to);
}

const std::string kMass = "EI3: 1.0, mass_per_length: 0.1, rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}";

std::string dynamic_model(const std::string& analysis) {
  return model_with("analysis:\n  type: static\n", analysis, model_with("EI3: 1.0}", kMass));
}

// A pendulum on a hinge (`joint` adds to the hinge's map) under gravity, in dynamics, with one controller (`keys` after
// its name) on line 9.
std::string pid_model(const std::string& keys, const std::string& joint = "") {
  return "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
         "joints:\n  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]" +
         joint +
         "}\n"
         "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"
         "analysis: {type: dynamic, duration: 0.05, step: 0.001}\n"
         "controllers:\n  - {name: servo, " +
         keys + "}\n";
}

std::string profile_model(const std::string& table) {
  return model_with("value: [0, 0, -0.1]}", "value: [0, 0, -0.1], profile: {type: table, file: " + table + "}}",
                    dynamic_model("analysis: {type: dynamic, duration: 0.1, step: 0.01}\n"));
}

// A soft rod of 0.2 m, the project's geometry.
rf::importer::TriMesh rod_mesh() {
  return rf::topology::make_swept_tube(
      rf::topology::straight_path(rf::Vec3::Zero(), rf::Vec3(0.2, 0, 0)), [](double) { return 0.01; },
      [](double) { return 0.0; }, 24, 10);
}

std::string rod_obj() { return rf::test::obj_text({{"rod", rod_mesh()}}); }

// Two boxes that share one edge, as one part: that edge has four triangles (non-manifold), and there is no hole.
rf::importer::TriMesh edge_sharing_boxes() {
  rf::importer::TriMesh a = rf::importer::make_box(rf::Vec3(0.02, 0.02, 0.2)), b = a;
  b.V.col(0).array() += 0.02;
  b.V.col(1).array() += 0.02;
  b.V.col(2).array() += 0.3;  // away from the rod
  a.V.col(2).array() += 0.3;
  rf::importer::TriMesh both;
  both.V.resize(a.n_vertices() + b.n_vertices(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.n_faces() + b.n_faces(), 3);
  both.F << a.F, (b.F.array() + a.n_vertices()).matrix();
  return both;
}

const std::string kProject = R"(title: catalogue rod
parameters:
  force: 0.01
geometry:
  - file: rod.obj
materials:
  silicone: {E: 1.0e6, nu: 0.45, density: 1100}
parts:
  - {select: rod, role: soft, material: silicone, stations: 11}
supports:
  - {part: rod, end: start, type: clamp}
loads:
  - {type: force, part: rod, end: end, value: [0, 0, "${-force}"]}
analysis:
  type: static
)";

std::string project_with(const std::string& from, const std::string& to) { return model_with(from, to, kProject); }

std::vector<File> project_files(const std::string& project) {
  return {{"project.yaml", project}, {"rod.obj", rod_obj()}};
}

const std::string kTet =
    "solid tet\n"
    "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n endloop\nendfacet\n"
    "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n endloop\nendfacet\n"
    "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 1\n  vertex 0 1 0\n endloop\nendfacet\n"
    "facet normal 1 1 1\n outer loop\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1\n endloop\nendfacet\n"
    "endsolid tet\n";

// A binary STL: 80-byte header, count, then 50 bytes per triangle.
std::string binary_stl(uint32_t declared, int written, float value) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&declared), 4);
  for (int t = 0; t < written; ++t) {
    float v[12] = {0, 0, 1, 0, 0, 0, value, 0, 0, 0, 1, 0};
    s.append(reinterpret_cast<const char*>(v), sizeof v);
    s.append(2, '\0');
  }
  return s;
}

const std::string kUrdfHead =
    "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n"
    "  <link name=\"base\"><visual><geometry><box size=\"0.1 0.1 0.1\"/></geometry></visual>"
    "</link>\n"
    "  <link name=\"forearm\"><visual><geometry><box size=\"0.1 0.1 0.1\"/></geometry>"
    "</visual></link>\n";

std::string urdf(const std::string& joint) { return kUrdfHead + joint + "</robot>\n"; }

void make_fifo(const fs::path& f) { ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0) << f; }

void solve_into_out(const fs::path& d) {
  const auto r = rf::test::run_rodforge("solve " + (d / "m.yaml").string() + " -q -o " + (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// Holds `out`'s lock as a running rodforge would (cli/output_folder.hpp), until this test program ends.
void hold_lock(const fs::path& out) {
  fs::create_directories(out);
  const int fd = ::open((out / ".rodforge.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string holder = std::to_string(::getpid()) + "\ncli_tests (bad-input catalogue)\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
}

std::vector<Case> catalogue() {
  const std::string solve_out = " -o {D}/out";
  std::vector<Case> c = {
      // ---------------------------------------------------------------- model file: syntax and encoding
      {"model/yaml-syntax",
       "an unclosed flow sequence",
       {{"m.yaml", model_with("[1, 0, 0]", "[1, 0, 0")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:13: error: YAML syntax error: end of sequence flow not found"},
      {"model/tab-indent",
       "a tab in the indentation",
       {{"m.yaml", model_with("    elements: 4", "\telements: 4")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:2: error: YAML syntax error"},
      {"model/duplicate-key",
       "the same key twice in a map",
       {{"m.yaml", model_with("    elements: 4", "    elements: 4\n    elements: 5")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:5: error: beams[0] 'arm': duplicate key 'elements' (first given at line 6)"},
      {"model/stray-comma",
       "a stray ',' at block level (yaml-cpp 0.7 loops forever on it)",
       {{"m.yaml", kModel + ",\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:14:1: error: YAML syntax error"},
      {"model/two-documents",
       "two YAML documents",
       {{"m.yaml", kModel + "---\ntitle: again\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:14:1: error: the file holds 2 YAML documents"},
      {"model/empty",
       "an empty file",
       {{"m.yaml", ""}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml: error: the model file is empty"},
      {"model/not-a-map",
       "a list where the model's map belongs",
       {{"m.yaml", "- a\n- b\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:1:1: error: expected the model as a map of sections"},
      {"model/binary",
       "a binary STL given as the model",
       {{"m.yaml", binary_stl(1, 1, 0.0f)}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:1:82: error: not a text file: a NUL byte here"},
      {"model/latin1",
       "a Latin-1 byte in the title",
       {{"m.yaml", model_with("catalogue", "catalogue caf\xE9")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:1:22: error: not UTF-8 text: the byte 0xE9 is not UTF-8"},
      {"model/deep-nesting",
       "10,000 nested flow sequences",
       {{"m.yaml", "title: " + std::string(10000, '[') + std::string(10000, ']') + "\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:1:20008: error: the YAML is nested too deeply here"},
      // ---------------------------------------------------------------- model file: keys and values
      {"model/unknown-section",
       "a misspelt section",
       {{"m.yaml", model_with("supports:", "suports:")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:8:1: error: unknown key 'suports' (did you mean 'supports'?)"},
      {"model/unknown-beam-key",
       "a misspelt key of a beam",
       {{"m.yaml", model_with("    elements: 4", "    elemnts: 4")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:5: error: beams[0] 'arm': unknown key 'elemnts' (did you mean 'elements'?)"},
      {"model/zero-elements",
       "elements: 0",
       {{"m.yaml", model_with("elements: 4", "elements: 0")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:15: error: beams[0] 'arm': elements must be >= 1, got 0"},
      {"model/fractional-elements",
       "elements: 2.5",
       {{"m.yaml", model_with("elements: 4", "elements: 2.5")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:15: error: beams[0] 'arm': elements: expected an integer, got the number 2.5"},
      {"model/word-for-number",
       "a word where a number belongs",
       {{"m.yaml", model_with("EA: 1.0e4", "EA: large")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:19: error: beams[0] 'arm': section: EA: expected a number, got the string 'large'"},
      {"model/negative-stiffness",
       "a negative EA",
       {{"m.yaml", model_with("EA: 1.0e4", "EA: -1.0e4")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:19: error: beams[0] 'arm': section: EA must be > 0"},
      {"model/nan-coordinate",
       "a NaN coordinate",
       {{"m.yaml", model_with("end: [1, 0, 0]", "end: [.nan, 0, 0]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:5:11: error: beams[0] 'arm': end[0] must be a finite number, got .nan"},
      {"model/inf-load",
       "an infinite force",
       {{"m.yaml", model_with("[0, 0, -0.1]", "[0, 0, -.inf]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:49: error: loads[0]: value[2] must be a finite number"},
      {"model/zero-length",
       "a beam whose start is its end",
       {{"m.yaml", model_with("end: [1, 0, 0]", "end: [0, 0, 0]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:5:10: error: beams[0] 'arm': 'end' is the same point as 'start'"},
      {"model/short-vector",
       "a force of two components",
       {{"m.yaml", model_with("[0, 0, -0.1]", "[0, -0.1]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:42: error: loads[0]: value: expected a list of 3 numbers, got a list of 2"},
      {"model/unknown-point",
       "a load on a point that does not exist",
       {{"m.yaml", model_with("point: arm.end", "point: arm.tip")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:26: error: loads[0]: unknown point 'arm.tip'"},
      {"model/unknown-item",
       "a support on a beam that does not exist",
       {{"m.yaml", model_with("point: arm.start", "point: leg.start")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:13: error: supports[0]: unknown point 'leg.start' (did you mean 'arm.start'?)"},
      {"model/unknown-load-type",
       "a misspelt load type",
       {{"m.yaml", model_with("type: force", "type: forse")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:12: error: loads[0]: unknown type 'forse' (did you mean 'force'?)"},
      {"model/unknown-support-type",
       "a misspelt support type",
       {{"m.yaml", model_with("type: clamp", "type: clmp")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:30: error: supports[0]: unknown type 'clmp' (did you mean 'clamp'?)"},
      {"model/unknown-material",
       "a section of a material that is not defined",
       {{"m.yaml", model_with("section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}",
                              "section: {material: steel, shape: {type: circle, radius: 0.01}}")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:25: error: beams[0] 'arm': section: unknown material 'steel'"},
      {"model/bad-poisson",
       "a Poisson ratio of 0.6",
       {{"m.yaml", model_with("beams:", "materials:\n  rubber: {E: 1.0e6, nu: 0.6, density: 1000}\nbeams:")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:3:26: error: materials 'rubber': nu must be in (-1, 0.5), got 0.6"},
      {"model/duplicate-name",
       "two beams of one name",
       {{"m.yaml", model_with("supports:",
                              "  - {name: arm, start: [0, 1, 0], end: [1, 1, 0], elements: 2, section: "
                              "{EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}}\nsupports:")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:8:12: error: beams[1] 'arm': duplicate name 'arm': already used by beams[0] (line 3)"},
      {"model/dotted-name",
       "a beam name with a '.'",
       {{"m.yaml", model_with("name: arm", "name: arm.1")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:3:11: error: beams[0] 'arm.1': name 'arm.1' must not contain '.'"},
      {"model/long-name",
       "a beam name of 5,000 characters",
       {{"m.yaml", model_with("name: arm", "name: " + std::string(5000, 'a'))}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:3:11: error: beams[0] 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...': name"},
      {"model/unknown-analysis",
       "a misspelt analysis type",
       {{"m.yaml", model_with("type: static", "type: statics")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:13:9: error: analysis: unknown type 'statics' (did you mean 'static'?)"},
      {"model/dynamic-no-step",
       "dynamics without a time step",
       {{"m.yaml", dynamic_model("analysis: {type: dynamic, duration: 1}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:11: error: analysis: missing required key 'step'"},
      {"model/step-past-duration",
       "a time step longer than the duration",
       {{"m.yaml", dynamic_model("analysis: {type: dynamic, duration: 0.1, step: 1}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:48: error: analysis: step must not exceed the duration"},
      {"model/modal-zero-modes",
       "a modal analysis asking for no modes",
       {{"m.yaml", dynamic_model("analysis: {type: modal, modes: 0}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:32: error: analysis: modes must be >= 1, got 0"},
      {"model/modal-unknown-about",
       "a misspelt state for the modes to be about",
       {{"m.yaml", dynamic_model("analysis: {type: modal, about: statics}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:32: error: analysis: unknown about 'statics' (did you mean 'static'?)"},
      {"model/modal-too-many-modes",
       "more modes than the model has degrees of freedom",
       {{"m.yaml", dynamic_model("analysis: {type: modal, modes: 30}\n")}},
       "solve {D}/m.yaml" + solve_out,
       2,
       "{D}/m.yaml:12:32: error: analysis: modes: 30 modes asked, but the model has 24 degrees of freedom",
       Left::kNoResults},
      {"model/modal-follower-load",
       "modes about an equilibrium under a follower load",
       {{"m.yaml", model_with("value: [0, 0, -0.1]}", "value: [0, 0, -0.1], follower: true}",
                              dynamic_model("analysis: {type: modal, about: static}\n"))}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:5: error: a follower load is not conservative"},
      {"solve/modal-static-fails",
       "modes about a static equilibrium that does not converge",
       {{"m.yaml", model_with("[0, 0, -0.1]", "[0, 0, -1.0e6]",
                              dynamic_model("analysis: {type: modal, about: static, max_load_steps: 3}\n"))}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "the static equilibrium (about: static) did not converge: static solve failed at load factor 0",
       Left::kFailedRun},
      {"solve/modal-no-mass",
       "modes of a model without mass",
       {{"m.yaml", model_with("analysis:\n  type: static\n", "analysis: {type: modal, modes: 2}\n")}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "modal analysis failed: node 'arm.1' has no inertia in its translation x",
       Left::kFailedRun},
      {"solve/static-mechanism",
       "statics of a mechanism: a pendulum on a hinge without spring or drive",
       {{"m.yaml",
         "rigid_bodies:\n  - {name: bob, mass: 1.0, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: [0, 0, -0.5]}\n"
         "joints:\n  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
         "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "the stiffness matrix is singular: a motion costs no energy in the unloaded state: it turns joint 'hinge' "
       "and moves 'bob' (a mechanism",
       Left::kFailedRun},
      {"model/linearize-unknown-point",
       "a linear model's output at a misspelt point",
       {{"m.yaml", dynamic_model("analysis: {type: linearize, inputs: [{load: 0}], outputs: [{point: arm.ned, "
                                 "quantity: position}]}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:68: error: analysis: outputs[0]: unknown point 'arm.ned' (did you mean 'arm.end'?)"},
      {"model/linearize-unknown-beam",
       "a linear model's strain output of a misspelt beam",
       {{"m.yaml", dynamic_model("analysis: {type: linearize, inputs: [{load: 0}], outputs: [{beam: amr, element: 0, "
                                 "quantity: strain}]}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:67: error: analysis: outputs[0]: unknown beam 'amr' (did you mean 'arm'?)"},
      {"model/linearize-unknown-joint",
       "a linear model's input at a joint the model does not have",
       {{"m.yaml", dynamic_model("analysis: {type: linearize, inputs: [{joint: shoulder}], outputs: [{point: arm.end, "
                                 "quantity: position}]}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:46: error: analysis: inputs[0]: unknown joint 'shoulder'"},
      {"model/linearize-no-inputs",
       "a linear model without inputs",
       {{"m.yaml", dynamic_model("analysis: {type: linearize, inputs: [], outputs: [{point: arm.end, quantity: "
                                 "position}]}\n")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:12:37: error: analysis: inputs: expected a non-empty list of inputs"},
      {"model/linearize-follower-load",
       "a linear model about an equilibrium under a follower load",
       {{"m.yaml", model_with("value: [0, 0, -0.1]}", "value: [0, 0, -0.1], follower: true}",
                              dynamic_model("analysis: {type: linearize, about: static, inputs: [{load: 0}], outputs: "
                                            "[{point: arm.end, quantity: position}]}\n"))}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:5: error: a follower load is not conservative: the linear model"},
      {"solve/linearize-static-fails",
       "a linear model about a static equilibrium that does not converge",
       {{"m.yaml", model_with("[0, 0, -0.1]", "[0, 0, -1.0e6]",
                              dynamic_model("analysis: {type: linearize, about: static, max_load_steps: 3, inputs: "
                                            "[{load: 0}], outputs: [{point: arm.end, quantity: position}]}\n"))}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "the static equilibrium (about: static) did not converge: static solve failed at load factor 0",
       Left::kFailedRun},
      {"model/controller-unknown-input",
       "a controller commanding a misspelt input",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.forse, kp: 10")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:53: error: controllers[0] 'servo': command: unknown input 'joint.hinge.forse' (did you mean "
       "'joint.hinge.force'?)"},
      {"model/controller-rigidly-driven-joint",
       "a controller pushing on a joint whose motion is prescribed",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.force, kp: 10",
                             ", motion: {type: ramp, start: 0, end: 1, to: 0.5}")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:53: error: controllers[0] 'servo': command: 'joint.hinge.force': joint 'hinge' is rigidly driven, "
       "so a force on it only changes its reaction"},
      {"model/controller-rigid-drive-target",
       "a controller moving the target of a rigid motion drive",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.target, kp: 10",
                             ", motion: {type: ramp, start: 0, end: 1, to: 0.5}")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:53: error: controllers[0] 'servo': command: joint 'hinge' is rigidly driven: a controller's "
       "command steps at every sample"},
      {"model/controller-unknown-joint",
       "a controller measuring a misspelt joint",
       {{"m.yaml", pid_model("measure: {joint: hnge}, command: joint.hinge.force, kp: 10")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:36: error: controllers[0] 'servo': measure: unknown joint 'hnge' (did you mean 'hinge'?)"},
      {"model/controller-point-component",
       "a controller measuring a point without saying which component",
       {{"m.yaml", pid_model("measure: {point: bob}, command: joint.hinge.force, kp: 10")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:28: error: controllers[0] 'servo': measure: missing required key 'component'"},
      {"model/controller-limits",
       "a controller whose limits are the wrong way round",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.force, kp: 10, limits: [5, -5]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:88: error: controllers[0] 'servo': limits: min 5 must be below max -5"},
      {"model/controller-anti-windup-without-limits",
       "a controller with anti-windup but no saturation",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.force, ki: 10, anti_windup: "
                             "back_calculation")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:93: error: controllers[0] 'servo': anti-windup needs limits: [min, max]"},
      {"model/controller-input-twice",
       "two controllers writing one input",
       {{"m.yaml", pid_model("measure: {joint: hinge}, command: joint.hinge.force, kp: 10}\n"
                             "  - {name: second, measure: {point: bob, component: x}, command: joint.hinge.force, "
                             "kp: 1")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:10:66: error: controllers[1] 'second': command: 'joint.hinge.force' is written by controllers[0] "
       "'servo' already"},
      {"model/state_feedback-gain-size",
       "a state feedback whose gain has a column too many",
       {{"m.yaml", pid_model("type: state_feedback, gain: K.mtx, commands: [joint.hinge.force]")},
        {"K.mtx", "%%MatrixMarket matrix array real general\n1 3\n10\n2\n0\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:47: error: controllers[0] 'servo': gain: 'K.mtx' is 1 x 3; it must be 1 x 2"},
      {"model/state_feedback-missing-gain",
       "a state feedback whose gain file does not exist",
       {{"m.yaml", pid_model("type: state_feedback, gain: K.mtx, commands: [joint.hinge.force]")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:47: error: controllers[0] 'servo': gain: cannot read the Matrix Market file"},
      {"model/state_feedback-pid-key",
       "a state feedback given a PID gain",
       {{"m.yaml", pid_model("type: state_feedback, gain: K.mtx, commands: [joint.hinge.force], kp: 10")},
        {"K.mtx", "%%MatrixMarket matrix array real general\n1 2\n10\n2\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:85: error: controllers[0] 'servo': 'kp' is not allowed for a state_feedback controller"},
      {"model/state_feedback-sensor-quantization-size",
       "a state feedback's sensor with a resolution too many",
       {{"m.yaml", pid_model("type: state_feedback, gain: K.mtx, commands: [joint.hinge.force], sensor: "
                             "{quantization: [0.001, 0.01, 0.01]}")},
        {"K.mtx", "%%MatrixMarket matrix array real general\n1 2\n10\n2\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:9:108: error: controllers[0] 'servo': sensor: quantization: a list of 3 resolutions; it must "
       "have one per component of x = [z; z'] (2, n_dof = 1)"},
      {"solve/controller-command-not-finite",
       "a controller whose command overflows",
       {{"m.yaml", pid_model("measure: {joint: hinge}, target: 1, command: joint.hinge.force, kp: 1.0e308, "
                             "offset: 1.0e308")}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "controller 'servo': its command to 'joint.hinge.force' is not finite at t = 0 s",
       Left::kFailedRun},
      {"model/unknown-joint-type",
       "a misspelt joint type",
       {{"m.yaml", kModel + "joints:\n  - {name: j, type: hinge, a: arm.end, b: ground}\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:15:21: error: joints[0]: unknown type 'hinge'"},
      {"model/unknown-output-point",
       "an output point that does not exist",
       {{"m.yaml", kModel + "outputs:\n  points: [arm.tip]\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:15:11: error: outputs.points: unknown point 'arm.tip'"},
      {"model/surface-missing",
       "a surface whose mesh file does not exist",
       {{"m.yaml", kModel + "surfaces:\n  - {name: skin, mesh: nowhere.ply, beam: arm}\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:15:24: error: surfaces[0] 'skin': mesh: cannot read '{D}/nowhere.ply': no such file"},
      {"model/surface-folder",
       "a surface whose mesh is a folder",
       {{"m.yaml", kModel + "surfaces:\n  - {name: skin, mesh: sub, beam: arm}\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:15:24: error: surfaces[0] 'skin': mesh: cannot read '{D}/sub': a folder, not a file",
       Left::kNotWritten,
       [](const fs::path& d) { fs::create_directories(d / "sub"); }},
      {"model/million-elements",
       "elements: 10000000 (would need 300 GB)",
       {{"m.yaml", model_with("elements: 4", "elements: 10000000")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:6:15: error: the model has 10,000,000 beam elements, which would need about 300 GB of memory"},
      {"model/billion-seconds",
       "duration: 1e9 with a step of 0.01 s",
       {{"m.yaml", dynamic_model("analysis: {type: dynamic, duration: 1.0e9, step: 0.01}\n")}},
       "solve {D}/m.yaml" + solve_out,
       2,
       "{D}/m.yaml:12:11: error: the analysis stores 100,000,000,001 frames",
       Left::kNoFolder},
      {"model/fibres-short",
       "a section's fibres with two points",
       {{"m.yaml", model_with("EI3: 1.0}", "EI3: 1.0, fibres: [[0, 0], [0.01, 0]]}")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:87: error: beams[0] 'arm': section: fibres: expected a list of at least 3 points [y, z] (the "
       "corners of the section's convex outline), got 2 points"},
      {"model/fibres-with-material",
       "fibres given with a material and shape",
       {{"m.yaml", model_with("section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}",
                              "section: {material: steel, shape: {type: circle, radius: 0.01}, modulus: 2.0e11}") +
                       "materials:\n  steel: {E: 2.0e11, nu: 0.3, density: 7850}\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:7:69: error: beams[0] 'arm': section: 'modulus' is not allowed with 'material' (the shape gives "
       "the fibres and the material the modulus)"},
      {"model/set-path",
       "run of a model file with --set of a path it does not have",
       {{"m.yaml", kModel}},
       "run {D}/m.yaml --set beams.arm.section.EI=2" + solve_out,
       2,
       "{D}/m.yaml: error: --set beams.arm.section.EI: 'beams.arm.section' has no 'EI' (did you mean 'EI2'?); it has: "
       "EA, GA2, GA3, GJ, EI2, EI3 (a path changes a value the file gives; add it to the file first to vary it)",
       Left::kNoFolder},
      {"model/set-negative",
       "run of a model file with --set of a negative bending stiffness by path",
       {{"m.yaml", kModel}},
       "run {D}/m.yaml --set beams.arm.section.EI2=-1" + solve_out,
       2,
       "{D}/m.yaml:7:64: error: beams[0] 'arm': section: EI2 must be > 0, got -1",
       Left::kNoFolder},
      {"model/missing",
       "a model file that does not exist",
       {},
       "validate {D}/nowhere.yaml",
       2,
       "{D}/nowhere.yaml: error: cannot open model file '{D}/nowhere.yaml': no such file"},
      {"model/folder",
       "a folder given as the model",
       {},
       "validate {D}",
       2,
       "{D}: error: cannot open model file '{D}': a folder, not a file"},
      {"model/fifo",
       "a FIFO given as the model",
       {},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml: error: cannot open model file '{D}/m.yaml': not a regular file",
       Left::kNotWritten,
       [](const fs::path& d) { make_fifo(d / "m.yaml"); }},
      {"model/link-loop",
       "a symbolic link that leads to itself",
       {},
       "solve {D}/m.yaml" + solve_out,
       2,
       "cannot read '{D}/m.yaml': a symbolic link that leads back to itself",
       Left::kNoFolder,
       [](const fs::path& d) { fs::create_symlink(d / "m.yaml", d / "m.yaml"); }},
      {"model/project-to-solve", "a project file given to solve", project_files(kProject),
       "solve {D}/project.yaml" + solve_out, 2, "rodforge solve: '{D}/project.yaml' is a project file",
       Left::kNoFolder},
      {"model/not-converging",
       "a load far past what Newton can follow in the increments allowed",
       {{"m.yaml", model_with("[0, 0, -0.1]", "[0, 0, -1.0e6]",
                              model_with("type: static\n", "type: static\n  max_load_steps: 3\n"))}},
       "solve {D}/m.yaml" + solve_out,
       1,
       "static solve failed at load factor 0: the limit of 3 load increments",
       Left::kFailedRun},
      // ---------------------------------------------------------------- profile tables
      {"profile/missing",
       "a profile table that does not exist",
       {{"m.yaml", profile_model("nowhere.csv")}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:85: error: loads[0]: profile: file: cannot read the table '{D}/nowhere.csv': no such file"},
      {"profile/fifo",
       "a profile table that is a FIFO",
       {{"m.yaml", profile_model("p.csv")}},
       "validate {D}/m.yaml",
       2,
       "not a regular file",
       Left::kNotWritten,
       [](const fs::path& d) { make_fifo(d / "p.csv"); }},
      {"profile/dev-zero",
       "/dev/zero as the profile table",
       {{"m.yaml", profile_model("/dev/zero")}},
       "validate {D}/m.yaml",
       2,
       "cannot read the table '/dev/zero': not a regular file"},
      {"profile/folder",
       "a folder as the profile table",
       {{"m.yaml", profile_model("sub")}},
       "validate {D}/m.yaml",
       2,
       "a folder, not a file",
       Left::kNotWritten,
       [](const fs::path& d) { fs::create_directories(d / "sub"); }},
      {"profile/decreasing",
       "a table whose time goes back",
       {{"m.yaml", profile_model("p.csv")}, {"p.csv", "t,v\n0,0\n0.2,1\n0.1,2\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/p.csv:4:1: error: time 0.1 s is not after the previous row's 0.2 s"},
      {"profile/three-columns",
       "a table of three columns",
       {{"m.yaml", profile_model("p.csv")}, {"p.csv", "0,0,0\n1,1,1\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/p.csv:1:1: error: expected two columns"},
      {"profile/word",
       "a word in a table row",
       {{"m.yaml", profile_model("p.csv")}, {"p.csv", "0,0\n1,one\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/p.csv:2:1: error: expected two finite numbers"},
      {"profile/nan",
       "a NaN value in a table",
       {{"m.yaml", profile_model("p.csv")}, {"p.csv", "0,0\n1,nan\n"}},
       "validate {D}/m.yaml",
       2,
       "{D}/p.csv:2:1: error: expected two finite numbers"},
      {"profile/one-row",
       "a table of one row",
       {{"m.yaml", profile_model("p.csv")}, {"p.csv", "t,v\n0,1\n"}},
       "validate {D}/m.yaml",
       2,
       "has 1 rows; a profile needs at least 2"},
      {"profile/points-order",
       "inline points whose time goes back",
       {{"m.yaml", model_with("profile: {type: table, file: p.csv}",
                              "profile: {type: table, points: [[0, 0], [1, 1], "
                              "[0.5, 2]]}",
                              profile_model("p.csv"))}},
       "validate {D}/m.yaml",
       2,
       "{D}/m.yaml:11:104: error: loads[0]: profile: points[2]: time 0.5 s is not after"},
      // ---------------------------------------------------------------- project file
      {"project/unknown-key", "a misspelt section of a project", project_files(project_with("parts:", "prts:")),
       "validate {D}/project.yaml", 2, "{D}/project.yaml:8:1: error: unknown section 'prts' (did you mean 'parts'?)"},
      {"project/missing-geometry", "a geometry file that does not exist",
       project_files(project_with("file: rod.obj", "file: nowhere.obj")), "run {D}/project.yaml" + solve_out, 2,
       "{D}/project.yaml:5:11: error: geometry: no such file 'nowhere.obj'", Left::kNoFolder},
      {"project/self-reference", "a parameter that refers to itself",
       project_files(project_with("force: 0.01", "force: \"${force}\"")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:3:10: error: parameters: 'force': parameter 'force' refers to itself"},
      {"project/forward-reference", "a parameter that refers to a later one",
       project_files(project_with("force: 0.01", "force: \"${later}\"\n  later: 2")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:3:10: error: parameters: 'force': parameter 'later' is defined further down (line 4)"},
      {"project/nested-reference", "a nested ${${...}}",
       project_files(project_with("\"${-force}\"", "\"${${force}}\"")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:13:54: error: '${' inside '${...}'"},
      {"project/bad-expression", "an expression muParser cannot read",
       project_files(project_with("force: 0.01", "force: \"2 * (3\"")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:3:10: error: parameters: 'force': bad expression '2 * (3': Missing parenthesis"},
      {"project/unknown-parameter", "a reference to no parameter",
       project_files(project_with("\"${-force}\"", "\"${-forse}\"")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:13:54: error: unknown parameter 'forse' (did you mean 'force'?)"},
      {"project/set-unknown", "--set of a parameter the project does not have", project_files(kProject),
       "run {D}/project.yaml --set pressure=3" + solve_out, 2,
       "{D}/project.yaml: error: --set pressure: the file has no parameter 'pressure'", Left::kNoFolder},
      {"project/set-word", "--set with a word for the value", project_files(kProject),
       "run {D}/project.yaml --set force=strong" + solve_out, 2, "--set 'force=strong': expected NAME=NUMBER",
       Left::kNoFolder},
      {"project/no-match", "a part selector that matches no part",
       project_files(project_with("select: rod", "select: tube")), "run {D}/project.yaml" + solve_out, 2,
       "{D}/project.yaml:9:14: error: parts[0]: 'tube' matches no part; parts: rod", Left::kNoFolder},
      {"project/unknown-material", "a soft part of a material that is not defined",
       project_files(project_with("material: silicone", "material: latex")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:9:41: error: parts: unknown material 'latex'; known: silicone"},
      {"project/stations", "stations: 10000000", project_files(project_with("stations: 11", "stations: 10000000")),
       "validate {D}/project.yaml", 2, "{D}/project.yaml:9:61: error: parts[0]: at most 10000 stations"},
      {"project/latin1", "a Latin-1 byte in a project's title",
       project_files(project_with("catalogue rod", "catalogue r\xF6hre")), "validate {D}/project.yaml", 2,
       "{D}/project.yaml:1:19: error: not UTF-8 text"},
      {"project/overwrite-input",
       "build into the folder of its own project, whose name is model.yaml",
       {{"model.yaml", kProject}, {"rod.obj", rod_obj()}},
       "build {D}/model.yaml -o {D}",
       2,
       "would overwrite the input '{D}/model.yaml'"},
      // ---------------------------------------------------------------- meshes
      {"mesh/empty",
       "an empty STL",
       {{"part.stl", ""}},
       "inspect {D}/part.stl",
       2,
       "{D}/part.stl: error: the file is empty"},
      {"mesh/truncated-stl",
       "a binary STL cut short",
       {{"part.stl", binary_stl(100, 3, 1.0f)}},
       "inspect {D}/part.stl",
       2,
       "{D}/part.stl: error: truncated binary STL: the header counts 100 triangles"},
      {"mesh/nan-stl",
       "a binary STL with NaN coordinates",
       {{"part.stl", binary_stl(4, 4, std::numeric_limits<float>::quiet_NaN())}},
       "inspect {D}/part.stl",
       2,
       "{D}/part.stl: error: part 'part': 4 coordinates are NaN or infinite; part dropped"},
      {"mesh/huge-coordinates",
       "coordinates of 1e30",
       {{"part.stl", binary_stl(4, 4, 1e30f)}},
       "inspect {D}/part.stl",
       2,
       "the file is corrupt or in the wrong unit"},
      {"mesh/degenerate",
       "triangles that all have zero area",
       {{"part.obj", "o flat\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"}},
       "inspect {D}/part.obj",
       2,
       "{D}/part.obj: error: part 'flat': all 1 triangles have zero area"},
      {"mesh/obj-index",
       "an OBJ face naming a vertex that does not exist",
       {{"part.obj", "o bad\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"}},
       "inspect {D}/part.obj",
       2,
       "{D}/part.obj: error: cannot read the file as a mesh or scene (assimp: OBJ: vertex index out of range)"},
      {"mesh/ascii-garbage",
       "an ASCII STL that is not one",
       {{"part.stl", "solid x\nthis is not an stl\n"}},
       "inspect {D}/part.stl",
       2,
       "{D}/part.stl: error: cannot read the file as a mesh or scene"},
      {"mesh/gltf-json",
       "a glTF whose JSON is broken",
       {{"part.gltf", "{\"asset\": {\"version\": \"2.0\"}, "}},
       "inspect {D}/part.gltf",
       2,
       "{D}/part.gltf: error: cannot read the file as a mesh or scene"},
      {"mesh/ply-header",
       "a PLY whose header promises more than it holds",
       {{"part.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 5\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}},
       "inspect {D}/part.ply",
       2,
       "{D}/part.ply: error: PLY body ends before element 'face' (header line 7) instance 2 of 5"},
      {"mesh/unknown-format",
       "a file of no mesh format",
       {{"part.xyz", "hello\n"}},
       "inspect {D}/part.xyz",
       2,
       "{D}/part.xyz: error: cannot read the file as a mesh or scene"},
      {"mesh/negative-density",
       "inspect --density -5",
       {{"part.stl", kTet}},
       "inspect {D}/part.stl --density -5",
       2,
       "rodforge: error: --density -5: must be a positive number"},
      {"mesh/stations",
       "build --stations 10000000",
       {{"rod.obj", rod_obj()}},
       "build {D}/rod.obj --stations 10000000 -o {D}/out",
       2,
       "--stations is at most 10000",
       Left::kNoFolder},
      {"mesh/one-station",
       "build --stations 1",
       {{"rod.obj", rod_obj()}},
       "build {D}/rod.obj --stations 1 -o {D}/out",
       2,
       "--stations must be at least 2",
       Left::kNoFolder},
      {"mesh/bad-material",
       "build --material with a word",
       {{"rod.obj", rod_obj()}},
       "build {D}/rod.obj --material E=soft -o {D}/out",
       2,
       "rodforge build: --material E=soft: 'E=soft': value is not a number",
       Left::kNoFolder},
      {"mesh/bad-unit",
       "build --unit furlong",
       {{"rod.obj", rod_obj()}},
       "build {D}/rod.obj --unit furlong -o {D}/out",
       2,
       "rodforge build: --unit 'furlong': expected m, mm, cm, in or metres per unit",
       Left::kNoFolder},
      {"mesh/bad-clamp",
       "build --clamp middle",
       {{"rod.obj", rod_obj()}},
       "build {D}/rod.obj --clamp middle -o {D}/out",
       2,
       "rodforge build: --clamp must be start, end or none, not 'middle'",
       Left::kNoFolder},
      {"mesh/non-manifold",
       "a soft part whose surface has a non-manifold edge",
       {{"b.obj", rf::test::obj_text({{"bracket", edge_sharing_boxes()}})}},
       "build {D}/b.obj -o {D}/out",
       2,
       "part 'bracket': the surface is not closed (0 hole(s), 1 non-manifold edge(s)); sections need a closed "
       "manifold solid",
       Left::kNoFolder},
      {"mesh/non-manifold-skeleton",
       "the same part with the skeleton centerline, which fills holes only",
       {{"b.obj", rf::test::obj_text({{"bracket", edge_sharing_boxes()}})}},
       "build {D}/b.obj --centerline skeleton -o {D}/out",
       2,
       "is not mended by any centerline option: repair the mesh or export it again",
       Left::kNoFolder},
      {"project/open-rigid",
       "a rigid part whose surface is open (non-manifold)",
       {{"project.yaml", project_with("select: rod, role: soft, material: silicone, stations: 11",
                                      "select: rod, role: soft, material: silicone, stations: 11}\n"
                                      "  - {select: bracket, role: rigid, material: silicone")},
        {"rod.obj", rf::test::obj_text({{"rod", rod_mesh()}, {"bracket", edge_sharing_boxes()}})}},
       "validate {D}/project.yaml",
       2,
       "rigid part 'bracket' has no mass properties: its surface is not closed (0 hole(s), 1 non-manifold edge(s))"},
      // ---------------------------------------------------------------- STEP
      {"step/garbage",
       "a STEP header followed by garbage",
       {{"part.step", "ISO-10303-21;\nHEADER;\nthis is not step\n"}},
       "inspect {D}/part.step",
       2,
       "{D}/part.step: error: cannot read the file as STEP"},
      {"step/no-solids",
       "a STEP file without shapes",
       {{"part.step",
         "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
         "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n"}},
       "inspect {D}/part.step",
       2,
       "{D}/part.step: error: the STEP file holds no shape OpenCASCADE can transfer"},
      // ---------------------------------------------------------------- URDF
      {"urdf/zero-axis",
       "a revolute joint of axis 0 0 0",
       {{"arm.urdf",
         urdf("  <joint name=\"elbow\" type=\"revolute\"><parent link=\"base\"/><child link=\"forearm\"/>"
              "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n")}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf:5:3: error: joint 'elbow' (revolute): its axis is zero"},
      {"urdf/dtd",
       "a document type declaration",
       {{"arm.urdf",
         "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [ <!ENTITY s \"0.1\"> ]>\n<robot name=\"a\"><link "
         "name=\"b\"/></robot>\n"}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf:2:1: error: a document type declaration"},
      {"urdf/latin1",
       "a Latin-1 byte in a link name",
       {{"arm.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"a\"><link name=\"b\xE4se\"/></robot>\n"}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf:2:30: error: not UTF-8 text"},
      {"urdf/malformed",
       "XML that does not close",
       {{"arm.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"a\"><link "}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf: error: cannot read the URDF (urdfdom: "},
      {"urdf/missing-mesh",
       "a link mesh that does not exist",
       {{"arm.urdf",
         "<?xml version=\"1.0\"?>\n<robot name=\"a\"><link name=\"b\"><visual><geometry><mesh "
         "filename=\"nowhere.stl\"/></geometry></visual></link></robot>\n"}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf: error: link 'b': visual mesh 'nowhere.stl' not found"},
      {"urdf/unknown-joint-type",
       "a joint of an unknown type",
       {{"arm.urdf", urdf("  <joint name=\"elbow\" type=\"hinge\"><parent link=\"base\"/><child link=\"forearm\"/>"
                          "</joint>\n")}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf: error: cannot read the URDF (urdfdom: Joint [elbow] has no known type [hinge]"},
      {"urdf/missing-link",
       "a joint to a link that does not exist",
       {{"arm.urdf", urdf("  <joint name=\"elbow\" type=\"fixed\"><parent link=\"base\"/><child link=\"hand\"/>"
                          "</joint>\n")}},
       "inspect {D}/arm.urdf",
       2,
       "{D}/arm.urdf: error: cannot read the URDF (urdfdom: Failed to build tree: child link [hand] of joint [elbow] "
       "not found)"},
      // ---------------------------------------------------------------- command line
      {"cli/mistyped-command",
       "rodforge solv",
       {},
       "solv {D}/m.yaml",
       2,
       "unknown command 'solv' (did you mean 'solve'?)"},
      {"cli/missing-out", "solve without -o", {{"m.yaml", kModel}}, "solve {D}/m.yaml", 2, "--out is required"},
      {"cli/unknown-flag",
       "an option solve does not have",
       {{"m.yaml", kModel}},
       "solve {D}/m.yaml --fast" + solve_out,
       2,
       "--fast",
       Left::kNoFolder},
      {"cli/export-format",
       "export to a format that does not exist",
       {{"m.yaml", kModel}},
       "export {D}/out --format docx",
       2,
       "rodforge: unknown format 'docx' (formats: ",
       Left::kNotWritten,
       solve_into_out},
      {"cli/export-no-results",
       "export of a folder with no results",
       {},
       "export {D} --format vtk",
       2,
       "rodforge: no results in '{D}': {D}/summary.json not found"},
      {"cli/plot-missing-table",
       "plot of a table that does not exist",
       {},
       "plot {D}/p.svg -s a={D}/nowhere.csv -y x",
       2,
       "{D}/nowhere.csv"},
      {"cli/export-truncated-table",
       "export of results whose nodes.csv was cut short",
       {{"m.yaml", kModel}},
       "export {D}/out --format vtk -o {D}/other",
       2,
       "{D}/out/tables/nodes.csv:9: expected 10 fields, got 3 (truncated or edited?)",
       Left::kNotWritten,
       [](const fs::path& d) {
         solve_into_out(d);
         const fs::path nodes = d / "out" / "tables" / "nodes.csv";
         const std::string text = rf::test::read_text(nodes);
         std::ofstream(nodes, std::ios::trunc) << text.substr(0, text.size() / 2);
       }},
      {"cli/export-changed-model",
       "export of results whose model file changed since",
       {{"m.yaml", kModel}},
       "export {D}/out --format vtk -o {D}/other",
       2,
       "'{D}/m.yaml' has changed since it was solved",
       Left::kNotWritten,
       [](const fs::path& d) {
         solve_into_out(d);
         std::ofstream(d / "m.yaml", std::ios::trunc) << model_with("elements: 4", "elements: 6");
       }},
      // ---------------------------------------------------------------- faults
      {"fault/folder-in-use",
       "an output folder another rodforge is writing",
       {{"m.yaml", kModel}},
       "solve {D}/m.yaml" + solve_out,
       3,
       "the output folder '{D}/out' is being written by another rodforge (process ",
       Left::kNoResults,
       [](const fs::path& d) { hold_lock(d / "out"); }},
      {"fault/output-is-a-file",
       "an output folder that is a file",
       {{"m.yaml", kModel}, {"out", "x"}},
       "solve {D}/m.yaml" + solve_out,
       3,
       "rodforge: cannot create output folder '{D}/out': Not a directory"},
      {"fault/file-size-limit",
       "a file-size limit of 100 kB (ulimit -f), as a full disk would",
       {{"m.yaml", model_with("elements: 4", "elements: 400")}},
       "solve {D}/m.yaml -q" + solve_out,
       3,
       "rodforge: cannot write '{D}/out/geometry/skin.rfskin': write failed",
       Left::kNoResults,
       nullptr,
       "ulimit -f 100;"},
  };
  return c;
}

std::string substitute(std::string text, const fs::path& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{D}", dir.string()},
                                   std::pair<std::string, std::string>{"{S}", rf::test::source_dir().string()}})
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  return text;
}

std::string status_of(const fs::path& summary) {
  const std::string text = rf::test::read_text(summary);
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(text, r, std::regex("\"status\": \"([a-z]+)\""));
    return r;
  }();
  return m.empty() ? std::string() : m[1].str();
}

// The first line of the output that is an error, with the case's folder written as D (for docs/errors.md).
std::string first_error(const std::string& output, const fs::path& dir) {
  std::istringstream in(output);
  std::string line, first, rodforge_line;
  while (std::getline(in, line) && first.empty()) {
    if (line.find(": error: ") != std::string::npos) first = line;
    if (rodforge_line.empty() && line.rfind("rodforge", 0) == 0) rodforge_line = line;
  }
  if (first.empty()) first = rodforge_line.empty() ? output.substr(0, output.find('\n')) : rodforge_line;
  for (size_t at = first.find(dir.string()); at != std::string::npos; at = first.find(dir.string()))
    first.replace(at, dir.string().size(), "D");
  std::string cell;
  for (char ch : first) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return cell.size() > 240 ? cell.substr(0, 240) + " ..." : cell;
}

// gtest names a failing case by its id, not by its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithItsCodeNamesThePlaceAndLeavesTheFolderAsSaid) {
  const Case& c = GetParam();
  std::string folder = c.id;
  std::replace(folder.begin(), folder.end(), '/', '_');
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_bad_input", folder);
  for (const File& f : c.files) std::ofstream(dir / f.name, std::ios::binary) << substitute(f.content, dir);
  if (c.setup) c.setup(dir);
  const std::string command = c.shell_prefix + rf::test::rodforge_exe() + " " + substitute(c.args, dir);
  const rf::test::ProcessResult r = rf::test::run_command("(" + command + ") </dev/null");
  EXPECT_EQ(r.exit_code, c.exit_code) << c.id << ": " << command << "\n" << r.output;
  if (!c.message.empty()) EXPECT_THAT(r.output, ::testing::HasSubstr(substitute(c.message, dir))) << c.id;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << c.id << "\n" << r.output;
  const fs::path out = dir / "out";
  switch (c.left) {
    case Left::kNoFolder:
      EXPECT_FALSE(fs::exists(out)) << c.id;
      break;
    case Left::kNoResults:
      EXPECT_FALSE(fs::exists(out / "summary.json")) << c.id;
      EXPECT_FALSE(fs::exists(out / "vtk" / "beams_000000.vtu")) << c.id;
      break;
    case Left::kFailedRun:
      EXPECT_EQ(status_of(out / "summary.json"), "failed") << c.id;
      EXPECT_TRUE(fs::exists(out / "tables" / "nodes.csv")) << c.id;
      break;
    case Left::kInterrupted:
      EXPECT_EQ(status_of(out / "summary.json"), "interrupted") << c.id;
      break;
    case Left::kNotWritten:
      break;
  }
  if (const char* md = std::getenv("RODFORGE_WRITE_ERRORS_MD")) {  // one row per case, appended in order
    std::ofstream(std::string(md) + ".rows", std::ios::app)
        << "| `" << c.id << "` | " << c.what << " | " << r.exit_code << " | " << first_error(r.output, dir) << " |\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name;
                           for (char ch : info.param.id)
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

// docs/errors.md lists every case of the catalogue with its exit code, in the catalogue's order.
TEST(BadInputCatalogue, HasAHundredCasesAndIsDocumented) {
  const std::vector<Case> cases = catalogue();
  EXPECT_GE(cases.size(), 100u);
  const std::string doc = rf::test::read_text(rf::test::source_path("docs/errors.md"));
  size_t at = 0;
  for (const Case& c : cases) {
    const std::string row = "| `" + c.id + "` | " + c.what + " | " + std::to_string(c.exit_code) + " | ";
    const size_t found = doc.find(row, at);
    EXPECT_NE(found, std::string::npos) << "docs/errors.md has no row, after the previous case's, starting " << row;
    if (found != std::string::npos) at = found;
  }
}

}  // namespace
