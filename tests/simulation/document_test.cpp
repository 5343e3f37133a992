// tests/simulation/document_test.cpp — a model built in code (include/rodforge/document.hpp): the tree it builds, a
// Simulation from it stepping as the sample file it copies does, its errors naming key paths, and its run() solved
// again by the CLI from the model.yaml it writes.
#include "rodforge/document.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rodforge/simulation.hpp"
#include "tests/test_utils/paths.hpp"

namespace {

namespace fs = std::filesystem;
using rodforge::Document;
using rodforge::Simulation;
using ::testing::HasSubstr;

fs::path doc_test_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rf_document_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string whole_file(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// samples/dynamics/flexible_pendulum_joint.yaml, key for key.
Document flexible_pendulum() {
  Document doc;
  doc["title"] = "Soft rod on a flexible, damped revolute joint";
  Document& rod = doc["beams"][0];  // filled before doc grows again (a reference into it, as into a std::vector)
  rod["name"] = "rod";
  rod["start"] = {0, 0, 0};
  rod["end"] = {1, 0, 0};
  rod["elements"] = 10;
  rod["section"] = Document::map({{"EA", 1.0e5},
                                  {"GA2", 1.0e5},
                                  {"GA3", 1.0e5},
                                  {"GJ", 5.0},
                                  {"EI2", 5.0},
                                  {"EI3", 5.0},
                                  {"mass_per_length", 0.1},
                                  {"rotary_inertia", {1.0e-4, 1.0e-4, 1.0e-4}}});
  doc["joints"] = Document::list({Document::map({{"name", "shoulder"},
                                                 {"type", "revolute"},
                                                 {"a", "ground"},
                                                 {"b", "rod.start"},
                                                 {"axis", {0, 1, 0}},
                                                 {"stiffness", 0.5},
                                                 {"damping", 0.05}})});
  doc["loads"] = Document::list({Document::map({{"type", "gravity"}, {"value", {0, 0, -9.81}}})});
  doc["analysis"] = Document::map(
      {{"type", "dynamic"}, {"duration", 2.0}, {"step", 0.005}, {"output_interval", 0.02}, {"rho_inf", 0.9}});
  doc["outputs"]["points"] = {"rod.end"};
  return doc;
}

// samples/controllers/pendulum_state_feedback.yaml, whose gain matrix is a file beside it.
Document state_feedback_pendulum() {
  Document doc;
  doc["title"] = "Pendulum with its poles placed by state feedback";
  doc["rigid_bodies"] = Document::list({Document::map({{"name", "bob"},
                                                       {"mass", 2.0},
                                                       {"inertia", {0.01, 0.02, 0.03}},
                                                       {"position", {0, 0, -0.5}},
                                                       {"angular_velocity", {0, 0.2, 0}},
                                                       {"velocity", {-0.1, 0, 0}}})});
  doc["joints"] = Document::list({Document::map({{"name", "hinge"},
                                                 {"type", "revolute"},
                                                 {"a", "ground"},
                                                 {"b", "bob"},
                                                 {"position", {0, 0, 0}},
                                                 {"axis", {0, 1, 0}}})});
  doc["loads"] = Document::list({Document::map({{"type", "gravity"}, {"value", {0, 0, -9.81}}})});
  doc["controllers"] = Document::list({Document::map({{"name", "poles"},
                                                      {"type", "state_feedback"},
                                                      {"about", "reference"},
                                                      {"gain", "pendulum_state_feedback_K.mtx"},
                                                      {"commands", {"joint.hinge.force"}}})});
  doc["analysis"] = Document::map({{"type", "dynamic"}, {"duration", 2.0}, {"step", 0.001}});
  doc["outputs"]["formats"] = {"csv"};
  return doc;
}

// The text of the error a Simulation of `doc` throws ("" when it throws none).
std::string document_error(const Document& doc, const std::map<std::string, double>& set = {}) {
  try {
    Simulation sim(doc, set);
  } catch (const rodforge::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Document, SubscriptsMakeMapsAndListsInOrder) {
  Document doc;
  EXPECT_EQ(doc.type(), Document::Type::Null);
  doc["b"] = 1;
  doc["a"][2] = "x";  // a list grown to 3 values, the first two null
  doc["b"] = 2.5;     // the same key: replaced in place
  ASSERT_EQ(doc.type(), Document::Type::Map);
  EXPECT_EQ(doc.keys(), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(doc.at("b").number(), 2.5);
  const Document& a = doc.at("a");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.at(0).type(), Document::Type::Null);
  EXPECT_EQ(a.at(2).string(), "x");
  EXPECT_TRUE(doc.contains("a"));
  EXPECT_FALSE(doc.contains("c"));

  const Document list = {1, true, "s", Document::map({{"k", {0.5}}})};
  ASSERT_EQ(list.type(), Document::Type::List);
  EXPECT_EQ(list.at(0).number(), 1.0);
  EXPECT_TRUE(list.at(1).boolean());
  EXPECT_EQ(list.at(2).string(), "s");
  EXPECT_EQ(list.at(3).at("k").at(0).number(), 0.5);
  EXPECT_EQ(list, (Document{1, true, "s", Document::map({{"k", {0.5}}})}));
  EXPECT_NE(list, (Document{1, true, "s"}));
  const Document one = Document::list({Document::map({{"k", 1}})});  // braces alone could be the map itself
  ASSERT_EQ(one.type(), Document::Type::List);
  EXPECT_EQ(one.size(), 1u);
  EXPECT_EQ(one.at(0).at("k").number(), 1.0);
}

TEST(Document, AskingAValueForWhatItIsNotThrows) {
  Document doc;
  doc["n"] = 3;
  EXPECT_THROW(doc[0], std::invalid_argument);  // a map has keys
  EXPECT_THROW(doc.at("n").string(), std::invalid_argument);
  EXPECT_THROW(doc.at("missing"), std::invalid_argument);
  EXPECT_THROW(doc["n"]["k"], std::invalid_argument);  // a number has no keys
  try {
    doc.push_back(1);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Document: push_back on a map (expected a list)");
  }
}

TEST(SimulationFromDocument, StepsAsTheSampleFileBitForBit) {
  const std::string file = rf::test::source_path("samples/dynamics/flexible_pendulum_joint.yaml").string();
  const std::map<std::string, double> set = {{"joints.shoulder.stiffness", 2.0}};
  Simulation from_file(file, set);
  Simulation from_doc(flexible_pendulum(), set);
  EXPECT_EQ(from_doc.file(), "");
  ASSERT_EQ(from_doc.node_count(), from_file.node_count());
  for (int step = 0; step < 200; ++step) {
    ASSERT_TRUE(from_file.step());
    ASSERT_TRUE(from_doc.step());
    ASSERT_EQ(from_doc.time(), from_file.time());
    for (int n = 0; n < from_file.node_count(); ++n) {
      const rodforge::NodeState a = from_file.node(n), b = from_doc.node(n);
      ASSERT_EQ(b.frame.position, a.frame.position) << "node " << n << " at t = " << from_file.time();
      ASSERT_EQ(b.frame.rotation, a.frame.rotation) << "node " << n;
      ASSERT_EQ(b.twist, a.twist) << "node " << n;
    }
    ASSERT_EQ(from_doc.joint("shoulder").q, from_file.joint("shoulder").q);
  }
}

TEST(SimulationFromDocument, RelativeFilesStartFromTheBaseFolder) {
  const fs::path samples = rf::test::source_path("samples/controllers");
  Simulation from_file((samples / "pendulum_state_feedback.yaml").string());
  Simulation from_doc(state_feedback_pendulum(), {}, {}, samples.string());
  for (int step = 0; step < 300; ++step) {
    ASSERT_TRUE(from_file.step());
    ASSERT_TRUE(from_doc.step());
    ASSERT_EQ(from_doc.joint("hinge").q, from_file.joint("hinge").q) << "step " << step;
    ASSERT_EQ(from_doc.controller("poles").command, from_file.controller("poles").command) << "step " << step;
  }
  // From the current folder the gain matrix is not there: the message names the key.
  EXPECT_THAT(document_error(state_feedback_pendulum()),
              HasSubstr("model (built in code): controllers[0].gain: error: "));
}

TEST(SimulationFromDocument, ErrorsNameTheKeyPathAndTheNearestKey) {
  Document unknown = flexible_pendulum();
  unknown["beams"][0]["section"]["EI22"] = 5.0;
  const std::string e1 = document_error(unknown);
  EXPECT_THAT(e1, HasSubstr("model (built in code): beams[0].section.EI22: error: "));
  EXPECT_THAT(e1, HasSubstr("did you mean 'EI2'"));
  EXPECT_THAT(e1, HasSubstr("1 error in the model built in code"));

  Document bad_value = flexible_pendulum();
  bad_value["beams"][0]["section"]["EA"] = -1.0;
  EXPECT_THAT(document_error(bad_value), HasSubstr("model (built in code): beams[0].section.EA: error: "));

  Document bad_type = flexible_pendulum();
  bad_type["beams"][0]["elements"] = "ten";
  EXPECT_THAT(document_error(bad_type), HasSubstr("model (built in code): beams[0].elements: error: "));

  Document bad_reference = flexible_pendulum();  // found by compile_model, with the reader's place
  bad_reference["joints"][0]["b"] = "rod.tip";
  EXPECT_THAT(document_error(bad_reference), HasSubstr("model (built in code): joints[0].b: error: "));

  Document duplicate = flexible_pendulum();  // an earlier use named by its path, not a line of generated text
  duplicate["rigid_bodies"] = Document::list({Document::map({{"name", "rod"}, {"mass", 1.0}, {"inertia", {1, 1, 1}}})});
  EXPECT_THAT(document_error(duplicate), HasSubstr("(at beams[0].name)"));

  EXPECT_THAT(document_error(flexible_pendulum(), {{"joints.shoulder.stifness", 1.0}}),
              HasSubstr("--set joints.shoulder.stifness"));
}

TEST(SimulationFromDocument, AProjectDocumentTakesItsParameters) {
  // With `parameters:` the document is a project file, resolved by the tagging passes; set gives a parameter.
  Document project = flexible_pendulum();
  project["parameters"]["L"] = 0.5;
  project["beams"][0]["end"] = {"${L}", 0, 0};
  Simulation from_project(project, {{"L", 1.0}});
  Simulation from_model(flexible_pendulum());
  for (int step = 0; step < 50; ++step) {
    ASSERT_TRUE(from_project.step());
    ASSERT_TRUE(from_model.step());
    ASSERT_EQ(from_project.point("rod.end").position, from_model.point("rod.end").position) << "step " << step;
  }
  project["beams"][0]["end"] = {"${Lx}", 0, 0};
  EXPECT_THAT(document_error(project),
              HasSubstr("model (built in code): beams[0].end[0]: error: unknown parameter 'Lx' (did you mean 'L'?)"));
}

TEST(SimulationFromDocument, RunWritesAModelFileTheCliSolvesTheSame) {
  const fs::path dir = doc_test_dir("run");
  const fs::path samples = rf::test::source_path("samples/controllers");
  Simulation from_doc(state_feedback_pendulum(), {}, {}, samples.string());
  from_doc.run((dir / "doc").string());
  Simulation from_file((samples / "pendulum_state_feedback.yaml").string());
  from_file.run((dir / "file").string());
  const fs::path model = dir / "doc" / "model" / "model.yaml";
  EXPECT_THAT(whole_file(model), HasSubstr("from a model built in code"));
  // rodforge solve of the model.yaml run() wrote: the same tables, digit for digit (numbers are written as the
  // shortest text that reads back to the same double, so equal text is equal bits).
  const std::string cmd =
      rf::test::rodforge_exe() + " solve " + model.string() + " -o " + (dir / "cli").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* table : {"joints.csv", "controllers.csv", "nodes.csv"}) {
    const std::string doc_table = whole_file(dir / "doc" / "tables" / table);
    EXPECT_GT(doc_table.size(), 1000u) << table;
    EXPECT_EQ(doc_table, whole_file(dir / "cli" / "tables" / table)) << table;
    EXPECT_EQ(doc_table, whole_file(dir / "file" / "tables" / table)) << table;
  }
  fs::remove_all(dir);
}

}  // namespace
