// cli/main.cpp — the rodforge command line (CLI11); wiring only.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/run_build.hpp"
#include "cli/run_export.hpp"
#include "cli/run_inspect.hpp"
#include "cli/run_plot.hpp"
#include "cli/run_project.hpp"
#include "cli/run_size_check.hpp"
#include "cli/run_solve.hpp"
#include "cli/run_study.hpp"
#include "common/diagnostics.hpp"
#include "common/regular_file.hpp"
#include "study/study_spec.hpp"

#ifndef RODFORGE_VERSION
#define RODFORGE_VERSION "unknown"
#endif

namespace {

// A mistyped command is named, with the nearest one (CLI11 alone reports only that arguments were unexpected).
// Options (a leading '-') are left to CLI11.
bool is_known_command(CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-') return true;
  std::vector<std::string> commands;
  for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) commands.push_back(sub->get_name());
  if (std::find(commands.begin(), commands.end(), word) != commands.end()) return true;
  const std::string guess = rf::closest_match(word, commands);
  std::cerr << "rodforge: unknown command '" << word << "'" << (guess.empty() ? "" : " (did you mean '" + guess + "'?)")
            << "; commands: ";
  for (size_t i = 0; i < commands.size(); ++i) std::cerr << (i ? ", " : "") << commands[i];
  std::cerr << "\n";
  return false;
}

// `solve` of a project file points to `run` instead of reporting every project key as unknown.
int solve_model_file(const rf::cli::SolveOptions& solve) {
  if (rf::cli::is_project_file(solve.model_path)) {
    std::cerr << "rodforge solve: '" << solve.model_path << "' is a project file (it has parameters, geometry or "
              << "parts): use `rodforge run " << solve.model_path << " -o " << solve.out_dir << "`\n";
    return rf::cli::kInputError;
  }
  return rf::cli::run_solve(solve);
}

}  // namespace

// CLI11's ExistingFile, in the words of every other reader (a loop of links, a FIFO, a folder named as such).
const CLI::Validator kInputFile(
    [](const std::string& path) {
      const std::string problem = rf::regular_file_problem(path);
      return problem.empty() ? std::string() : "cannot read '" + path + "': " + problem;
    },
    "FILE");

// A speed factor of simulated over wall time: finite and positive (CLI11's PositiveNumber prints DBL_MAX in full).
const CLI::Validator kPositiveSpeed(
    [](const std::string& text) {
      double v = 0.0;
      size_t used = 0;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
      }
      return used == text.size() && std::isfinite(v) && v > 0.0
                 ? std::string()
                 : "'" + text +
                       "' is not a speed: give simulated seconds per wall second, a positive number (1: real "
                       "time, 0.5: half speed)";
    },
    "SPEED");

constexpr const char* kOutputsHelp =
    "what the run writes besides summary.json, comma separated: csv, vtk, animation, report, png, stl, obj, ply, "
    "3mf, gltf, glb (default: the model's outputs.formats, else csv,vtk,animation,report)";
constexpr const char* kAllowLarge =
    "run past the size limits (input files over 16 MB, memory beyond this machine's, more than 10,000 frames or "
    "more output than the disk has free; docs/limits.md)";
constexpr const char* kRealtime =
    "dynamics: hold the solve back to the wall clock (--realtime=2: twice real time) and report how late the steps "
    "were (stderr and summary.json's realtime)";

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) would kill the process with SIGXFSZ in the middle of a write; ignored, the
  // write fails with EFBIG and is reported as any full disk is (exit 3, the files finished so far kept).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"rodforge: CAD assemblies of robots with deformable bodies and flexible joints to geometrically "
               "exact simulation models and results"};
  app.set_version_flag("--version", std::string("rodforge ") + RODFORGE_VERSION);
  app.require_subcommand(1);

  rf::cli::SolveOptions solve;
  auto* cmd_solve = app.add_subcommand("solve", "solve a model file and write results to a folder");
  cmd_solve->add_option("model", solve.model_path, "model file (YAML)")->required()->check(kInputFile);
  cmd_solve->add_option("-o,--out", solve.out_dir, "output folder (created if missing)")->required();
  cmd_solve->add_flag("-q,--quiet", solve.quiet, "no progress or summary on stderr");
  cmd_solve->add_flag("--allow-large", solve.allow_large, kAllowLarge);
  cmd_solve->add_option("--outputs", solve.outputs, kOutputsHelp)->delimiter(',');
  // A string: CLI11 reads a double flag's "=0.5" as false.
  std::string realtime;
  cmd_solve->add_flag("--realtime{1}", realtime, kRealtime)->check(kPositiveSpeed);

  std::string validate_path;
  auto* cmd_validate = app.add_subcommand("validate", "check a model file and report every problem in it");
  cmd_validate->add_option("file", validate_path, "model file (YAML)")->required();
  bool validate_allow_large = false;
  cmd_validate->add_flag("--allow-large", validate_allow_large, kAllowLarge);

  rf::cli::InspectOptions inspect;
  auto* cmd_inspect = app.add_subcommand("inspect", "import a CAD, mesh or URDF file; print its parts, frames, "
                                                     "joints, repair report and mass properties");
  cmd_inspect->add_option("file", inspect.path, "STEP, URDF or any mesh/scene file assimp reads")->required();
  cmd_inspect->add_flag("--json", inspect.json, "machine-readable output on stdout");
  cmd_inspect->add_option("--unit", inspect.unit, "file unit of mesh files: m, mm, cm, in, or metres per unit");
  cmd_inspect->add_option("--density", inspect.density, "density for mass properties [kg/m^3]")->capture_default_str();
  cmd_inspect->add_option("--open-part", inspect.open_part, "mass of open parts: none, thin-shell, given")->capture_default_str();
  cmd_inspect->add_option("--thickness", inspect.thickness, "shell thickness for --open-part thin-shell [m]");
  cmd_inspect->add_option("--mass", inspect.mass, "mass for --open-part given [kg]");
  cmd_inspect->add_option("--deflection", inspect.deflection, "STEP chord deflection, relative to each solid's size")->capture_default_str();
  cmd_inspect->add_flag("--fuse-solids", inspect.fuse_solids, "STEP: fuse the solids of one shape into one part");
  cmd_inspect->add_option("--urdf-geometry", inspect.urdf_geometry, "URDF: visual, collision or both")->capture_default_str();
  cmd_inspect->add_option("--package", inspect.packages, "URDF: package folder, NAME=DIR (repeatable)")->delimiter(',');
  cmd_inspect->add_flag("--no-repair", inspect.no_repair, "report the meshes as read, without welding or orienting");
  cmd_inspect->add_option("--union-slabs", inspect.union_slabs, "overlapping shells: slab levels integrated exactly")
      ->capture_default_str()->check(CLI::PositiveNumber);

  rf::cli::ExportOptions export_opt;
  auto* cmd_export = app.add_subcommand("export", "re-export the results of an earlier solve in other formats, "
                                                   "without solving again");
  cmd_export->add_option("results", export_opt.results_dir, "output folder of `rodforge solve`")->required();
  cmd_export->add_option("-f,--format", export_opt.formats,
                         "formats, comma separated: vtk, glb, gltf, stl, obj, ply, 3mf, csv, report, png")->delimiter(',');
  cmd_export->add_option("-o,--out", export_opt.out_dir, "write here instead of into the results folder");
  cmd_export->add_option("--frames", export_opt.frames, "per-frame meshes: all or last")->capture_default_str();
  cmd_export->add_flag("-q,--quiet", export_opt.quiet, "no summary on stderr");

  rf::cli::PlotOptions plot_opt;
  auto* cmd_plot = app.add_subcommand("plot", "plot one quantity of several result tables against each other "
                                               "(e.g. design variants), as SVG and a merged CSV");
  cmd_plot->add_option("svg", plot_opt.out_svg, "plot to write (.svg)")->required();
  cmd_plot->add_option("-s,--series", plot_opt.series, "LABEL=TABLE.csv, one per curve (repeatable)")->required();
  cmd_plot->add_option("-y,--y", plot_opt.y, "column to plot, or |a,b,c| for the norm of several")->required();
  cmd_plot->add_option("-x,--x", plot_opt.x, "column of the abscissa")->capture_default_str();
  cmd_plot->add_option("-w,--where", plot_opt.where, "COLUMN=VALUE: only rows of one item, e.g. point=tip_c.end");
  cmd_plot->add_option("--csv", plot_opt.out_csv, "also write the merged table here");
  cmd_plot->add_option("--title", plot_opt.title, "plot title");
  cmd_plot->add_option("--x-label", plot_opt.x_label, "abscissa label with unit");
  cmd_plot->add_option("--y-label", plot_opt.y_label, "ordinate label with unit");
  rf::cli::BuildOptions build;
  auto* cmd_build = app.add_subcommand("build", "resolve a project file, or a mesh file as a project whose parts are "
                                               "all soft, into a model file and per-beam reports (fast path or "
                                               "skeleton centerline, sections; a branched part as welded beams)");
  cmd_build->add_option("file", build.file, "project file (.yaml) or mesh file (STL, OBJ, ...)")
      ->required()
      ->check(kInputFile);
  cmd_build->add_option("-o,--out", build.out_dir, "output folder: model.yaml and parts/<beam>/")->required();
  cmd_build->add_option("--part", build.part, "mesh file: only this part");
  cmd_build->add_option("--material", build.material, "mesh file: E=Pa,nu=-,rho=kg/m^3 (or G=Pa for nu)")->capture_default_str();
  cmd_build->add_option("--unit", build.unit, "mesh file: file unit: m, mm, cm, in, or metres per unit");
  cmd_build->add_option("--centerline", build.centerline,
                        "mesh file: auto (fast path when it applies, else skeleton), fast, skeleton, or "
                        "x,y,z;x,y,z;... [m]: this polyline");
  cmd_build->add_option("--stations", build.stations, "mesh file: stations along each beam")->capture_default_str();
  cmd_build->add_option("--clamp", build.clamp, "mesh file: support at each part's start (a branched part's root), "
                                               "end (its tips), or none")->capture_default_str();
  cmd_build->add_flag("-q,--quiet", build.quiet, "no summary on stderr");
  cmd_build->add_option("--set", build.set, "project file: NAME=VALUE overrides a parameter (repeatable)");
  cmd_build->add_flag("--allow-large", build.allow_large, kAllowLarge);

  rf::cli::ProjectOptions project;
  auto* cmd_run = app.add_subcommand("run", "a project file from CAD to results in one go: import, extract beams and "
                                             "bodies, place joints, supports and loads, solve, export");
  cmd_run->add_option("project", project.project_path, "project file, or model file (YAML)")
      ->required()
      ->check(kInputFile);
  cmd_run->add_option("-o,--out", project.out_dir, "output folder: results, and the built model in OUT/model/")->required();
  cmd_run->add_option("--set", project.set,
                      "NAME=VALUE overrides a parameter of the project; PATH=VALUE a number of a model file, "
                      "such as joints.shoulder.stiffness=0.8 (repeatable)");
  cmd_run->add_flag("-q,--quiet", project.quiet, "no progress or summary on stderr");
  cmd_run->add_flag("--allow-large", project.allow_large, kAllowLarge);
  cmd_run->add_option("--outputs", project.outputs, kOutputsHelp)->delimiter(',');
  cmd_run->add_flag("--realtime{1}", realtime, kRealtime)->check(kPositiveSpeed);
  cmd_run->add_flag("--reuse", project.reuse,
                    "keep the results in OUT when they are of the same model (the hash of "
                    "the built model.yaml) instead of solving again");

  rf::cli::StudyOptions study;
  auto* cmd_study = app.add_subcommand("study",
                                       "run every design of a study file (variants of one project), check "
                                       "each against the study's criteria, tabulate them (docs/studies.md)");
  cmd_study->add_option("study", study.study_path, "study file (YAML)")->check(kInputFile);
  cmd_study->add_option("-o,--out", study.out_dir, "output folder: results.csv, junit.xml, designs/ID/");
  cmd_study->add_option("-j,--jobs", study.jobs, "local: designs run at a time (default: the machine's cores)")
      ->check(CLI::PositiveNumber);
  cmd_study->add_flag("-q,--quiet", study.quiet, "no progress or summary on stderr");
  cmd_study->add_option("--executor", study.executor, "local (worker processes here) or slurm (one job array)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  cmd_study->add_option("--partition", study.slurm.partition, "slurm: the partition (sbatch --partition)");
  cmd_study->add_option("--time", study.slurm.time, "slurm: time limit of each task (sbatch --time)");
  cmd_study->add_option("--array-throttle", study.slurm.array_throttle, "slurm: at most K tasks at once")
      ->check(CLI::PositiveNumber);
  cmd_study->add_flag("--no-wait", study.no_wait, "slurm: submit and return; --collect DIR tabulates later");
  cmd_study->add_option("--collect", study.collect_dir, "tabulate what the designs in DIR have (after --no-wait)");
  cmd_study->add_flag("--retry-failed", study.retry_failed,
                      "run only the designs without a result or whose status is error or timeout");
  cmd_study->add_option("--keep", study.keep, "full outputs (VTK, GLB, report) for worst:K, failed or all designs")
      ->check(CLI::Validator(
          [](std::string& v) {
            if (v == "failed" || v == "all") return std::string();
            if (v.rfind("worst:", 0) == 0 && v.size() > 6 && v.size() < 12 &&
                v.find_first_not_of("0123456789", 6) == std::string::npos && std::stoul(v.substr(6)) > 0)
              return std::string();
            return "expected worst:K (K >= 1), failed or all, got '" + v + "'";
          },
          "worst:K|failed|all"));
  cmd_study->add_option("--task-list", study.task_list, "")->group("");  // a Slurm task (slurm_executor.hpp)
  cmd_study->add_option("--task-index", study.task_index, "")->group("");

  if (argc > 1 && !is_known_command(app, argv[1])) return rf::cli::kInputError;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : rf::cli::kInputError;
  }
  try {
    // A YAML file's size first: parsing a huge one takes minutes and gigabytes before any message.
    const auto yaml_fits = [](const std::string& path, bool allow_large) {
      const std::string ext = std::filesystem::path(path).extension().string();
      return (ext != ".yaml" && ext != ".yml") || rf::cli::input_file_fits(path, allow_large);
    };
    if ((*cmd_solve && !rf::cli::input_file_fits(solve.model_path, solve.allow_large)) ||
        (*cmd_validate && !rf::cli::input_file_fits(validate_path, validate_allow_large)) ||
        (*cmd_run && !rf::cli::input_file_fits(project.project_path, project.allow_large)) ||
        (*cmd_study && !study.study_path.empty() && !rf::cli::input_file_fits(study.study_path, false)) ||
        (*cmd_build && !yaml_fits(build.file, build.allow_large)))
      return rf::cli::kInputError;
    solve.realtime = project.realtime = realtime.empty() ? 0.0 : std::stod(realtime);
    if (*cmd_solve) return solve_model_file(solve);
    if (*cmd_validate && rf::study::is_study_file(validate_path)) return rf::cli::run_validate_study(validate_path);
    if (*cmd_validate)
      return rf::cli::is_project_file(validate_path)
                 ? rf::cli::run_validate_project(validate_path, validate_allow_large)
                 : rf::cli::run_validate(validate_path, validate_allow_large);
    if (*cmd_export) return rf::cli::run_export(export_opt);
    if (*cmd_plot) return rf::cli::run_plot(plot_opt);
    if (*cmd_inspect) return rf::cli::run_inspect(inspect);
    if (*cmd_run) return rf::cli::run_project(project);
    if (*cmd_build) return rf::cli::run_build(build);
    if (*cmd_study) {
      if (study.collect_dir.empty() && (study.study_path.empty() || study.out_dir.empty())) {
        std::cerr << "rodforge study: give a study file and -o DIR (or --collect DIR)\n";
        return rf::cli::kInputError;
      }
      if (!study.collect_dir.empty() && !study.study_path.empty()) {
        std::cerr << "rodforge study: --collect DIR takes the study recorded in DIR; give no study file with it\n";
        return rf::cli::kInputError;
      }
      if (study.executor != "slurm" && (study.no_wait || !study.slurm.partition.empty() || !study.slurm.time.empty() ||
                                        study.slurm.array_throttle > 0)) {
        std::cerr << "rodforge study: --no-wait, --partition, --time and --array-throttle are for --executor slurm\n";
        return rf::cli::kInputError;
      }
      return rf::cli::run_study(study);
    }
  } catch (const std::bad_alloc&) {  // past the estimate of docs/limits.md, or with --allow-large
    std::cerr << "rodforge: out of memory: the model is too large for this machine (docs/limits.md)\n";
    return rf::cli::kInputError;
  } catch (const std::exception& e) {
    std::cerr << "rodforge: internal error: " << e.what() << "\n";
    return rf::cli::kInternalError;
  }
  return rf::cli::kInternalError;
}
