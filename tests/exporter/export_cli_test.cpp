// tests/exporter/export_cli_test.cpp — `rodforge solve` default outputs and `rodforge export`: re-export
// without solving, refusal of results from a changed model, unknown formats, unwritable folders, and
// no temporary or truncated file left under a final name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tests/test_utils/process.hpp"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

using rf::test::ProcessResult;

ProcessResult run(const std::string& args) { return rf::test::run_rodforge(args); }

fs::path export_temp_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_export_cli_test", name); }

std::string read(const fs::path& f) { return rf::test::read_text(f); }

void expect_no_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// A solved copy of the tip-load sample (copied, so tests can change the model file).
struct Solved {
  fs::path dir, model, out;
};
Solved solve(const std::string& name) {
  Solved s;
  s.dir = export_temp_dir(name);
  s.model = s.dir / "model.yaml";
  fs::copy_file(rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml"), s.model);
  s.out = s.dir / "out";
  const ProcessResult r = run("solve " + s.model.string() + " -o " + s.out.string() + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return s;
}

}  // namespace

TEST(ExportCli, SolveWritesTablesSeriesAnimationAndReportByDefault) {
  const Solved s = solve("defaults");
  for (const char* f : {"summary.json", "tables/nodes.csv", "tables/elements.csv", "tables/stations.csv",
                        "tables/points.csv", "tables/reactions.csv", "beams.pvd", "surfaces.pvd", "animation.glb",
                        "report.html", "plots/deformed.svg", "plots/displacement_arm.end.svg", "plots/forces_arm.svg",
                        "plots/moments_arm.svg", "geometry/skin.rfskin"})
    EXPECT_TRUE(fs::exists(s.out / f)) << f;
  EXPECT_FALSE(fs::exists(s.out / "meshes"));  // per-frame meshes only on request
  const auto j = nlohmann::json::parse(read(s.out / "summary.json"));
  EXPECT_THAT(j["model"]["hash"].get<std::string>(), HasSubstr("fnv1a64:"));
  // The report opens offline: no scripts, no remote resources.
  const std::string html = read(s.out / "report.html");
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_EQ(html.find("http://cdn"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  const std::string plot = read(s.out / "plots/displacement_arm.end.svg");
  EXPECT_THAT(plot, HasSubstr("load factor"));
  EXPECT_THAT(plot, HasSubstr("displacement [m]"));
  // Tables: one header line, comma separated, as pandas reads them by default.
  const std::string reactions = read(s.out / "tables/reactions.csv");
  EXPECT_EQ(reactions.substr(0, reactions.find('\n')), "step,time,point,node,Fx,Fy,Fz,Mx,My,Mz");
  expect_no_temporaries(s.out);
}

TEST(ExportCli, ReExportsStoredResultsWithoutSolving) {
  const Solved s = solve("reexport");
  const std::string nodes_before = read(s.out / "tables/nodes.csv");
  const ProcessResult r = run("export " + s.out.string() + " --format stl,obj,ply,3mf,gltf,glb,vtk,csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"stl", "obj", "ply", "3mf", "gltf", "glb"}) {
    EXPECT_TRUE(fs::exists(s.out / "meshes" / f / (std::string("frame_000000.") + f))) << f;
    EXPECT_GT(std::distance(fs::directory_iterator(s.out / "meshes" / f), fs::directory_iterator{}), 1) << f;
  }
  EXPECT_EQ(read(s.out / "tables/nodes.csv"), nodes_before);  // the stored results are left alone
  // Another folder, last frame only.
  const fs::path other = s.dir / "other";
  const ProcessResult r2 = run("export " + s.out.string() + " --format stl --frames last -o " + other.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(other / "meshes" / "stl"), fs::directory_iterator{}), 1);
  expect_no_temporaries(s.out);
  expect_no_temporaries(other);
}

namespace {

// The largest |y tick| of a plot (the y axis's labels are right-aligned).
double largest_y_tick(const std::string& svg) {
  static const std::regex tick("text-anchor=\"end\">([^<]+)</text>");
  double x = 0.0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator(); ++it)
    x = std::max(x, std::abs(std::stod((*it)[1].str())));
  return x;
}

std::string plot_title(const std::string& svg) {
  const auto a = svg.find("font-size=\"15\">") + 15;
  return svg.substr(a, svg.find('<', a) - a);
}

}  // namespace

// A bar curled by its active stress alone carries no section force: the force and moment plots say they are
// zero within round-off and keep the scale of the active stress; the curvature and the active stress are
// plotted. A loaded cantilever's shear force is a force, plotted as one.
TEST(ExportCli, SectionForcesOfRoundOffAreSaidToBeZeroAndTheActiveStressIsPlotted) {
  const fs::path dir = export_temp_dir("active");
  const double M = 0.64;  // N m; EI = 0.8 N m^2: curvature 0.8 1/m
  std::ofstream(dir / "bar.yaml")
      << "beams:\n  - name: bar\n    start: [0, 0, 0]\n    end: [0.5, 0, 0]\n    elements: 8\n"
         "    section: {EA: 2.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.6, EI2: 0.8, EI3: 0.8, mass_per_length: 0.2, "
         "rotary_inertia: [1e-4, 5e-5, 5e-5]}\n"
         "supports:\n  - {point: bar.start, type: clamp}\n"
         "loads:\n  - {type: active_stress, beam: bar, stress: [0, 0, 0, 0, 0, 0.64]}\n";
  const ProcessResult r = run("solve " + (dir / "bar.yaml").string() + " -o " + (dir / "out").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path plots = dir / "out" / "plots";
  for (const char* f : {"forces_bar.svg", "moments_bar.svg"}) {
    const std::string svg = read(plots / f);
    EXPECT_THAT(plot_title(svg), HasSubstr("along bar: zero to within round-off (largest ")) << f;
    EXPECT_GE(largest_y_tick(svg), 0.5 * (f[0] == 'f' ? M / 0.5 : M)) << f;  // not stretched round-off
  }
  const std::string active = read(plots / "active_moments_bar.svg");
  EXPECT_THAT(plot_title(active), HasSubstr("active section moments along bar"));
  EXPECT_NEAR(largest_y_tick(active), M, 0.3 * M);
  EXPECT_TRUE(fs::exists(plots / "active_forces_bar.svg"));
  EXPECT_GE(largest_y_tick(read(plots / "curvatures_bar.svg")), 0.8);
  // The elements table holds the deformation: curvature M / EI where the actuation acts.
  const std::string elements = read(dir / "out" / "tables" / "elements.csv");
  const auto row = elements.find("\n2,1,bar,3,");
  ASSERT_NE(row, std::string::npos) << elements;
  std::istringstream cells(elements.substr(row + 1, elements.find('\n', row + 1) - row - 1));
  std::vector<double> v;
  for (std::string c; std::getline(cells, c, ',');) v.push_back(c == "bar" ? 0.0 : c.empty() ? NAN : std::stod(c));
  ASSERT_EQ(v.size(), 19u);            // the fibre columns are empty: the section has no shape (the last not counted)
  EXPECT_NEAR(v[9], M / 0.8, 1e-12);   // curvature_z
  EXPECT_NEAR(v[15], 0.0, 1e-12 * M);  // M_z

  const Solved s = solve("loaded");
  const std::string forces = read(s.out / "plots/forces_arm.svg");
  EXPECT_EQ(plot_title(forces).find("round-off"), std::string::npos) << plot_title(forces);
  EXPECT_TRUE(fs::exists(s.out / "plots/curvatures_arm.svg"));
  EXPECT_FALSE(fs::exists(s.out / "plots/active_moments_arm.svg"));
}

// What a run writes is chosen by outputs.formats in the model file, or by --outputs on solve and run, which wins.
TEST(ExportCli, OutputFormatsChooseWhatARunWrites) {
  const fs::path dir = export_temp_dir("formats");
  const fs::path model = dir / "model.yaml";
  fs::copy_file(rf::test::source_path("samples/benchmarks/cantilever_tip_load.yaml"), model);
  auto present = [](const fs::path& out) {
    std::vector<std::string> found;
    for (const char* f : {"summary.json", "tables/nodes.csv", "tables/reactions.csv", "beams.pvd", "animation.glb",
                          "report.html", "plots", "meshes/stl"})
      if (fs::exists(out / f)) found.push_back(f);
    return found;
  };
  ProcessResult r = run("solve " + model.string() + " -o " + (dir / "csv").string() + " -q --outputs csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(present(dir / "csv"), ::testing::ElementsAre("summary.json", "tables/nodes.csv", "tables/reactions.csv"));
  EXPECT_THAT(r.output, HasSubstr("/csv/tables/"));

  std::ofstream(model, std::ios::app) << "  formats: [vtk, stl]\n";  // the sample ends with its outputs section
  r = run("solve " + model.string() + " -o " + (dir / "vtk").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(present(dir / "vtk"), ::testing::ElementsAre("summary.json", "beams.pvd", "meshes/stl"));
  EXPECT_THAT(r.output, Not(HasSubstr("tables/")));
  r = run("solve " + model.string() + " -o " + (dir / "report").string() + " -q --outputs report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(present(dir / "report"), ::testing::ElementsAre("summary.json", "report.html", "plots"));

  r = run("solve " + model.string() + " -o " + (dir / "bad").string() + " --outputs csv,vtx");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--outputs: unknown output format 'vtx' (did you mean 'vtk'?)"));
  EXPECT_FALSE(fs::exists(dir / "bad"));

  // A project: the model it builds is written in OUT/model/ whatever the formats.
  r = run("run " + rf::test::source_path("samples/soft_finger/project.yaml").string() + " -o " +
          (dir / "project").string() + " -q --outputs csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(present(dir / "project"),
              ::testing::ElementsAre("summary.json", "tables/nodes.csv", "tables/reactions.csv"));
  EXPECT_TRUE(fs::exists(dir / "project" / "model" / "model.yaml"));
  // The CAD skin is stored with the tables: a later export draws the finger's own surface.
  ASSERT_TRUE(fs::exists(dir / "project" / "geometry" / "skin.rfskin"));
  r = run("export " + (dir / "project").string() + " --format stl --frames last -o " + (dir / "exported").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path stl = dir / "exported" / "meshes" / "stl";
  ASSERT_TRUE(fs::exists(stl)) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(stl), fs::directory_iterator{}), 1);
}

// Every plots/NAME.svg gets a plots/NAME.png (decoded and checked in svg_to_png_test) when asked: by the model
// file's outputs.png_plots, or by `rodforge export --format png`. Not by default.
TEST(ExportCli, PngPlotsNextToEverySvgWhenAsked) {
  auto expect_pngs = [](const fs::path& plots) {
    int n_svg = 0;
    for (const auto& e : fs::directory_iterator(plots)) {
      if (e.path().extension() != ".svg") continue;
      ++n_svg;
      const fs::path png = fs::path(e.path()).replace_extension(".png");
      ASSERT_TRUE(fs::exists(png)) << png;
      EXPECT_EQ(read(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    }
    EXPECT_EQ(n_svg, 6);  // deformed, displacement of arm.start and arm.end, forces, moments and curvatures of arm
  };
  const Solved s = solve("png");
  EXPECT_FALSE(fs::exists(s.out / "plots/deformed.png"));
  ProcessResult r = run("export " + s.out.string() + " --format png");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_pngs(s.out / "plots");
  EXPECT_THAT(read(s.out / "report.html"), HasSubstr("<a href=\"plots/deformed.png\">PNG</a>"));
  expect_no_temporaries(s.out);

  std::ofstream(s.model, std::ios::app) << "  png_plots: true\n";  // the sample ends with its outputs section
  const fs::path out2 = s.dir / "out2";
  r = run("solve " + s.model.string() + " -o " + out2.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_pngs(out2 / "plots");
}

TEST(ExportCli, UnknownFormatListsTheKnownOnes) {
  const Solved s = solve("format");
  const ProcessResult r = run("export " + s.out.string() + " --format vtk,fbx");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown format 'fbx'"));
  EXPECT_THAT(r.output, HasSubstr("vtk, glb, gltf, stl, obj, ply, 3mf, csv"));
}

TEST(ExportCli, ResultsOfAChangedModelAreRefused) {
  const Solved s = solve("changed");
  std::ofstream(s.model, std::ios::app) << "# edited after the solve\n";
  const ProcessResult r = run("export " + s.out.string() + " --format vtk");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("older or changed model"));
  EXPECT_THAT(r.output, HasSubstr("solve it again"));
  const ProcessResult none = run("export " + (s.dir / "nothing").string() + " --format vtk");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.output, HasSubstr("summary.json not found"));
}

// A model file that has become a FIFO (or a device) is refused, not read: reading it would block forever.
TEST(ExportCli, AModelFileThatIsNoLongerARegularFileIsRefused) {
  const Solved s = solve("fifo");
  fs::remove(s.model);
  ASSERT_EQ(::mkfifo(s.model.c_str(), 0600), 0);
  const ProcessResult r = run("export " + s.out.string() + " --format vtk");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the model file of these results, '" + s.model.string() +
                                  "', cannot be read: not a regular file"));
  fs::remove(s.model);
}

TEST(ExportCli, UnwritableOutputFolderIsReported) {
  const Solved s = solve("unwritable");
  const fs::path blocker = s.dir / "file";
  std::ofstream(blocker) << "x";
  const ProcessResult r = run("export " + s.out.string() + " --format vtk -o " + (blocker / "sub").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.output, HasSubstr("cannot create output folder"));
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path ro = s.dir / "ro";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    const ProcessResult r2 = run("export " + s.out.string() + " --format vtk -o " + ro.string());
    EXPECT_EQ(r2.exit_code, 3);
    fs::permissions(ro, fs::perms::owner_all);
  }
}

// A truncated or edited table is found before anything is written: the message names the table's line, and the
// formats asked for are not half rewritten.
TEST(ExportCli, ATruncatedTableIsNamedAtItsLineBeforeAnythingIsWritten) {
  const Solved s = solve("truncated");
  const fs::path nodes = s.out / "tables/nodes.csv";
  const std::string original = read(nodes);
  std::string text = original;
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  ASSERT_GT(lines, 20u);
  // Cut the table in the middle of a row, two thirds through.
  size_t cut = 0;
  for (size_t k = 0; k < lines * 2 / 3; ++k) cut = text.find('\n', cut) + 1;
  const int cut_line = static_cast<int>(lines * 2 / 3) + 1;
  text.resize(cut + 7);
  std::ofstream(nodes, std::ios::binary | std::ios::trunc) << text;
  const fs::path other = s.dir / "other";
  const ProcessResult r = run("export " + s.out.string() + " --format vtk,obj -o " + other.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(nodes.string() + ":" + std::to_string(cut_line) + ": expected "));
  EXPECT_FALSE(fs::exists(other / "vtk")) << r.output;
  EXPECT_FALSE(fs::exists(other / "meshes")) << r.output;
  // A number that is not one is named too, with its column: the first row's z made a word.
  std::string header_and_row = original.substr(0, original.find('\n', original.find('\n') + 1) + 1);
  size_t z = header_and_row.find('\n') + 1;
  for (int comma = 0; comma < 5; ++comma) z = header_and_row.find(',', z) + 1;
  header_and_row.replace(z, header_and_row.find(',', z) - z, "zero");
  std::ofstream(nodes, std::ios::binary | std::ios::trunc) << header_and_row;
  const ProcessResult r2 = run("export " + s.out.string() + " --format vtk -o " + other.string());
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_THAT(r2.output, HasSubstr(nodes.string() + ":2: z 'zero' is not a number"));
}

// A modal run's modes are results that are not frames: re-exported from tables/modes.csv and mode_shapes.csv, they
// give the files the solve would have written, byte for byte.
TEST(ExportCli, ModesOfAModalRunAreExportedAsTheSolveWritesThem) {
  const fs::path d = export_temp_dir("modal");
  const std::string sample = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  ASSERT_EQ(run("solve " + sample + " -q -o " + (d / "full").string()).exit_code, 0);
  ASSERT_EQ(run("solve " + sample + " -q --outputs csv -o " + (d / "lean").string()).exit_code, 0);
  ASSERT_FALSE(fs::exists(d / "lean" / "modes.pvd"));
  const ProcessResult r = run("export " + (d / "lean").string() + " -f vtk,glb,report -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto full = nlohmann::json::parse(read(d / "full" / "summary.json"));
  const auto lean = nlohmann::json::parse(read(d / "lean" / "summary.json"));
  EXPECT_EQ(lean["modes"], full["modes"]);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "full")) {
    const std::string rel = fs::relative(e.path(), d / "full").string();
    if (rel == "modes.pvd" || rel.rfind("modes/", 0) == 0 || rel.rfind("vtk/modes_", 0) == 0) {
      ++files;
      ASSERT_TRUE(fs::exists(d / "lean" / rel)) << rel;
      EXPECT_TRUE(read(e.path()) == read(d / "lean" / rel)) << rel;
    }
  }
  EXPECT_EQ(files, 1 + 6 + 6);  // the series, 6 mode frames, 6 animations
  EXPECT_THAT(read(d / "lean" / "report.html"), HasSubstr("<h2>Modes</h2>"));
  // Into another folder, the mode tables go along with the frames' tables.
  ASSERT_EQ(run("export " + (d / "full").string() + " -f csv -q -o " + (d / "copy").string()).exit_code, 0);
  for (const char* table : {"tables/modes.csv", "tables/mode_shapes.csv"})
    EXPECT_TRUE(read(d / "full" / table) == read(d / "copy" / table)) << table;
  expect_no_temporaries(d);
}

TEST(ExportCli, DampedModesKeepTheirRootsThroughAnExport) {
  const fs::path d = export_temp_dir("damped_modes");
  std::ofstream(d / "model.yaml")
      << "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
      << "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], "
      << "stiffness: 3, damping: 0.2}]\nanalysis: {type: modal, modes: 1}\n";
  ASSERT_EQ(run("solve " + (d / "model.yaml").string() + " -q --outputs csv -o " + (d / "out").string()).exit_code, 0);
  const auto solved = nlohmann::json::parse(read(d / "out" / "summary.json"));
  const ProcessResult r = run("export " + (d / "out").string() + " -f report -q -o " + (d / "again").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto again = nlohmann::json::parse(read(d / "again" / "summary.json"));
  EXPECT_EQ(again["modes"], solved["modes"]);
  EXPECT_THAT(read(d / "again" / "report.html"), HasSubstr("joint dampers: damped roots"));
}

TEST(ExportCli, AModeShapeTableWithoutAllItsRowsIsNamedBeforeAnythingIsWritten) {
  const fs::path d = export_temp_dir("modal_truncated");
  const std::string sample = rf::test::source_path("samples/benchmarks/cantilever_modes.yaml").string();
  ASSERT_EQ(run("solve " + sample + " -q --outputs csv -o " + (d / "out").string()).exit_code, 0);
  const fs::path shapes = d / "out" / "tables" / "mode_shapes.csv";
  std::string text = read(shapes);
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // the last mode's last node
  std::ofstream(shapes, std::ios::trunc) << text;
  const ProcessResult r = run("export " + (d / "out").string() + " -f vtk -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("mode_shapes.csv: mode 6 has no row for node"));
  EXPECT_FALSE(fs::exists(d / "out" / "modes.pvd"));
  EXPECT_FALSE(fs::exists(d / "out" / "beams.pvd"));
}

// A linear model's files and summary.json's "linear" object go along with its frames.
TEST(ExportCli, ALinearizeRunKeepsItsLinearModelThroughAnExport) {
  const fs::path d = export_temp_dir("linear");
  const std::string sample = rf::test::source_path("samples/benchmarks/pendulum_linearize.yaml").string();
  ASSERT_EQ(run("solve " + sample + " -q --outputs csv -o " + (d / "out").string()).exit_code, 0);
  const ProcessResult r = run("export " + (d / "out").string() + " -f vtk -q -o " + (d / "again").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto solved = nlohmann::json::parse(read(d / "out" / "summary.json"));
  const auto again = nlohmann::json::parse(read(d / "again" / "summary.json"));
  ASSERT_TRUE(solved.contains("linear"));
  EXPECT_EQ(again["linear"], solved["linear"]);
  int files = 0;
  for (const auto& e : fs::directory_iterator(d / "out" / "linear")) {
    ++files;
    EXPECT_TRUE(read(e.path()) == read(d / "again" / "linear" / e.path().filename())) << e.path();
  }
  EXPECT_GT(files, 4);
}
