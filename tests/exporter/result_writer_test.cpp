// tests/exporter/result_writer_test.cpp — the dispatcher of a run's sinks: which families a run writes, and
// that every sink is begun once, fed every stored frame once and in order, and finished once before summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "exporter/result_writer.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;
using namespace rf;
using exporter::OutputFamily;

namespace {

constexpr char kBeamAndBodyModel[] = R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 2.0}
rigid_bodies:
  - {name: hand, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [1.1, 0, 0], attached_to: arm.end}
supports:
  - {point: arm.start, type: clamp}
)";

using rf::test::compile;

fs::path fresh_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_result_writer_test", name); }

// Every file and folder under `dir`, relative to it.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> r;
  for (const auto& e : fs::recursive_directory_iterator(dir)) r.insert(fs::relative(e.path(), dir).string());
  return r;
}

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Frames 0..n-1 at the reference poses, with zero strains and stresses; frame n-1 is the last.
void feed(exporter::ResultWriter& w, const solver::Model& m, int n) {
  static const std::vector<Vec6> zero(m.n_elements, Vec6::Zero());
  for (int k = 0; k < n; ++k) {
    exporter::FrameData f;
    f.step = k;
    f.time = static_cast<double>(k) / (n - 1);
    f.X_WN = &m.node_X0;
    f.elem_strain = &zero;
    f.elem_stress = &zero;
    w.write_frame(f, k == n - 1);
  }
}

exporter::RunSummary converged(const solver::Model& m) {
  exporter::RunSummary run;
  run.status = "converged";
  run.analysis = "static";
  run.X_WN = m.node_X0;
  return run;
}

// Records what the dispatcher calls.
struct Calls {
  int begin = 0, finish = 0;
  std::vector<int> steps, every_step;
  std::vector<std::size_t> element_frames;  // size of each frame's element frames
  bool summary_before_finish = false;
};

class RecordingSink : public exporter::Sink {
 public:
  explicit RecordingSink(Calls& calls) : calls_(calls) {}
  void begin(const exporter::SinkContext& run) override {
    ++calls_.begin;
    out_ = run.out;
  }
  void on_step(const exporter::FrameData& step) override { calls_.every_step.push_back(step.step); }
  void on_frame(const exporter::Frame& frame) override {
    calls_.steps.push_back(frame.data.step);
    calls_.element_frames.push_back(frame.element_frames.H_A.size());
  }
  void finish(const exporter::RunSummary&) override {
    ++calls_.finish;
    calls_.summary_before_finish = fs::exists(out_ / "summary.json");
  }

 private:
  Calls& calls_;
  fs::path out_;
};

}  // namespace

TEST(OutputFamilies, FollowTheWriterOptions) {
  exporter::WriterOptions o;
  EXPECT_EQ(exporter::output_families(o),
            (std::vector<OutputFamily>{OutputFamily::tables, OutputFamily::vtk, OutputFamily::animation,
                                       OutputFamily::plots, OutputFamily::report}));
  o.mesh_formats = {"stl"};
  o.report = false;
  o.vtk = false;
  EXPECT_EQ(exporter::output_families(o),
            (std::vector<OutputFamily>{OutputFamily::tables, OutputFamily::animation, OutputFamily::meshes}));
  o.tables = false;  // nodes.csv and elements.csv are still written
  EXPECT_EQ(exporter::output_families(o).front(), OutputFamily::tables);
  o.contract_tables = false;
  o.animation = false;
  EXPECT_EQ(exporter::output_families(o), std::vector<OutputFamily>{OutputFamily::meshes});
}

TEST(ResultWriter, OnlyTheTablesSinkWritesOnlyTables) {
  const solver::Model m = compile(kBeamAndBodyModel);
  const fs::path dir = fresh_dir("tables");
  {
    exporter::ResultWriter w(m, dir, exporter::WriterOptions{}, {OutputFamily::tables});
    EXPECT_TRUE(w.skin().parts.empty());  // no family of the run draws surfaces
    feed(w, m, 3);
    w.finish(converged(m));
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"summary.json", "tables", "tables/nodes.csv", "tables/elements.csv",
                                                 "tables/stations.csv", "tables/points.csv", "tables/reactions.csv"}));
  EXPECT_EQ(line_count(dir / "tables" / "nodes.csv"), 1 + 3 * static_cast<std::size_t>(m.n_nodes));
  EXPECT_EQ(line_count(dir / "tables" / "elements.csv"), 1 + 3 * static_cast<std::size_t>(m.n_elements));
  fs::remove_all(dir);
}

TEST(ResultWriter, EverySinkSeesEveryStoredFrameOnceAndFinishesOnceBeforeTheSummary) {
  const solver::Model m = compile(kBeamAndBodyModel);
  const fs::path dir = fresh_dir("recording");
  exporter::WriterOptions o;
  o.all_steps = false;  // stored: the reference and the last frame
  Calls calls;
  {
    exporter::ResultWriter w(m, dir, o, {});
    w.add_sink(std::make_unique<RecordingSink>(calls));
    EXPECT_EQ(calls.begin, 1);
    feed(w, m, 4);
    w.finish(converged(m));
  }
  EXPECT_EQ(calls.begin, 1);
  EXPECT_EQ(calls.every_step, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(calls.steps, (std::vector<int>{0, 3}));
  EXPECT_EQ(calls.element_frames, (std::vector<std::size_t>(2, static_cast<std::size_t>(m.n_elements))));
  EXPECT_EQ(calls.finish, 1);
  EXPECT_FALSE(calls.summary_before_finish);
  // With no family chosen, the run still has its summary and its tables/ folder, and nothing else.
  EXPECT_EQ(listing(dir), (std::set<std::string>{"summary.json", "tables"}));
  fs::remove_all(dir);
}

TEST(ResultWriter, FamiliesAreFedInTheirOrderWhateverTheListOrder) {
  const solver::Model m = compile(kBeamAndBodyModel);
  const fs::path a = fresh_dir("ordered"), b = fresh_dir("reversed");
  for (const auto& [dir, families] :
       {std::make_pair(a, std::vector<OutputFamily>{OutputFamily::plots, OutputFamily::report}),
        std::make_pair(b, std::vector<OutputFamily>{OutputFamily::report, OutputFamily::plots})}) {
    exporter::ResultWriter w(m, dir, exporter::WriterOptions{}, families);
    feed(w, m, 2);
    w.finish(converged(m));
  }
  // The report embeds the plots, so it is written after them in both runs.
  auto read = [](const fs::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string report = read(a / "report.html");
  EXPECT_NE(report.find("plots/deformed.svg"), std::string::npos);
  EXPECT_EQ(report, read(b / "report.html"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// energy.csv has a row for every step of a dynamic run, stored as a frame or not; nodes.csv the stored ones.
TEST(ResultWriter, TheEnergyTableHasEveryStepAndTheNodeTableTheStoredFrames) {
  const solver::Model m = compile(kBeamAndBodyModel);
  const fs::path dir = fresh_dir("energy");
  exporter::WriterOptions o;
  o.all_steps = false;
  o.dynamics = true;
  {
    exporter::ResultWriter w(m, dir, o, {OutputFamily::tables});
    static const std::vector<Vec6> zero(m.n_elements, Vec6::Zero()), still(m.n_nodes, Vec6::Zero());
    for (int k = 0; k < 5; ++k) {
      exporter::EnergyRow e;
      e.step = k;
      e.time = 0.25 * k;
      e.kinetic = 1.5 * k;
      exporter::FrameData f;
      f.step = k;
      f.time = e.time;
      f.X_WN = &m.node_X0;
      f.velocity = f.acceleration = &still;
      f.elem_strain = f.elem_stress = &zero;
      f.energy = &e;
      w.write_frame(f, k == 4);
    }
    exporter::RunSummary run = converged(m);
    run.analysis = "dynamic";
    w.finish(run);
  }
  const auto rows = rf::test::read_csv(dir / "tables" / "energy.csv");
  ASSERT_EQ(rows.size(), 5u);  // steps 0..4
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(rows[k].at("step"), std::to_string(k));
    EXPECT_DOUBLE_EQ(std::stod(rows[k].at("kinetic")), 1.5 * k);
  }
  EXPECT_EQ(line_count(dir / "tables" / "nodes.csv"), 1 + 2 * static_cast<std::size_t>(m.n_nodes));
  EXPECT_FALSE(fs::exists(dir / "tables" / "joints.csv"));  // the model has no joints
  fs::remove_all(dir);
  // `rodforge export` has no solver steps: no energy table at all, rather than an empty one.
  o.step_tables = false;
  {
    exporter::ResultWriter w(m, dir, o, {OutputFamily::tables});
    feed(w, m, 2);
    w.finish(converged(m));
  }
  EXPECT_TRUE(fs::exists(dir / "tables" / "nodes.csv"));
  EXPECT_FALSE(fs::exists(dir / "tables" / "energy.csv"));
  fs::remove_all(dir);
}
