// cli/run_project.cpp — orchestration of the project commands: tagging::resolve_project, then the files of
// `build`, then `solve` on what was built.
#include "cli/run_project.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "cli/json_file.hpp"
#include "cli/output_folder.hpp"
#include "cli/run_build.hpp"
#include "cli/run_size_check.hpp"
#include "cli/run_solve.hpp"
#include "cli/write_part_surface.hpp"
#include "common/item_names.hpp"
#include "common/regular_file.hpp"
#include "exporter/atomic_file.hpp"
#include "exporter/part_reports.hpp"
#include "exporter/write_results.hpp"
#include "model/compile_model.hpp"
#include "model/number_at_path.hpp"
#include "model/read_spec_yaml.hpp"
#include "model/referenced_files.hpp"
#include "model/write_spec.hpp"
#include "tagging/resolve_project.hpp"

namespace rf::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

bool parse_overrides(const std::vector<std::string>& set, std::map<std::string, double>& out, std::string& error) {
  for (const auto& s : set) {
    const auto eq = s.find('=');
    double v = 0.0;
    size_t used = 0;
    bool ok = eq != std::string::npos && eq > 0;
    if (ok) {
      try {
        v = std::stod(s.substr(eq + 1), &used);
        ok = used == s.size() - eq - 1 && std::isfinite(v);
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) {
      error = "--set '" + s + "': expected NAME=NUMBER";
      return false;
    }
    out[s.substr(0, eq)] = v;
  }
  return true;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Whether `text` is a model file (beams or rigid bodies, no project sections) rather than a project file.
bool is_model_text(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && !(root["parameters"] || root["geometry"] || root["parts"]) &&
           (root["beams"] || root["rigid_bodies"]);
  } catch (...) {
    return false;  // the project reader reports what is wrong with it
  }
}

/// A model file run as a project: `--set PATH=VALUE` changes its values by path (model/number_at_path.hpp)
/// before it is read, and its relative file references keep starting from its own folder.
tagging::ResolvedProject read_model_with_values(const std::string& text, const std::string& path,
                                                const std::map<std::string, double>& values, DiagnosticSink& sink) {
  tagging::ResolvedProject project;
  project.file = path;
  project.spec.file = path;
  std::optional<YAML::Node> root = model::parse_yaml_document(text, path, sink, "model file");
  if (!root) return project;
  for (const auto& [name, value] : values)
    if (const std::string problem = model::set_number_at_path(*root, name, value); !problem.empty())
      sink.error(SourceLoc{path}, "--set " + name + ": " + problem);
  if (sink.has_errors()) return project;
  project.spec = model::read_spec_from_node(*root, path, sink);
  project.input_files.push_back(path);  // and the files it refers to, which run_project adds for every spec
  return project;
}

// Resolves and compiles the project (so that every error shows before anything is written).
bool resolve(const ProjectOptions& o, tagging::ResolvedProject& project) {
  std::map<std::string, double> values;
  if (std::string error; !parse_overrides(o.set, values, error)) {
    std::cerr << "rodforge: " << error << "\n";
    return false;
  }
  DiagnosticSink sink;
  project = resolve_input(o.project_path, values, o.allow_large, o.out_dir, sink, nullptr,
                          o.text.empty() ? nullptr : &o.text);
  for (const auto& d : sink.diagnostics()) std::cerr << (o.describe ? o.describe(d) : d.format()) << "\n";
  if (sink.has_errors()) {
    std::cerr << "rodforge: " << sink.error_count() << (sink.error_count() == 1 ? " error" : " errors") << " in '"
              << o.project_path << "'; nothing written\n";
    return false;
  }
  return true;
}

// The CAD surfaces, in world metres at the reference state, as PLY files under `out`, and the model's surfaces
// that bind them: a soft part's to its beam (a branched one's to all its beams), a rigid part's to its body,
// the ground's to the ground. Mesh paths are relative to the project file's folder, as the spec's paths are.
void write_surfaces(tagging::ResolvedProject& project, const fs::path& out) {
  const fs::path project_dir = fs::absolute(fs::path(project.file)).parent_path();
  std::set<std::string> used;
  for (const auto& sf : project.surfaces) {
    const std::string file = name_characters(sf.name).substr(0, kMaxItemNameLength);  // CAD node paths can be long
    const std::string folder = (sf.on_beam ? "parts/" : "bodies/") + sf.item + "/";
    std::string rel = folder + file + ".ply";
    for (int k = 2; used.count(rel); ++k) rel = folder + file + "_" + std::to_string(k) + ".ply";
    used.insert(rel);
    exporter::ensure_directory((out / rel).parent_path());
    importer::Part part;
    part.name = sf.name;
    part.mesh = sf.mesh_W;
    write_part_surface(part, out / rel);
    model::SurfaceSpec s;
    s.src = s.mesh_src = s.target_src = SourceLoc{project.file};
    s.name = sf.name;
    s.mesh = fs::relative(fs::absolute(out / rel), project_dir).string();
    if (!sf.branches.empty()) {
      s.beams = sf.branches;
      s.beams_src.assign(sf.branches.size(), s.src);
    } else if (sf.on_beam) {
      s.beam = sf.item;
    } else {
      s.body = sf.item;
    }
    project.spec.surfaces.push_back(s);
  }
}

/// What a run's results were made from, for `run --reuse` (OUT/model/inputs.json): this program (its size and
/// modification time), the project file, the overrides and outputs asked for, the content hash of every file
/// the project read, and of the model built from them.
nlohmann::json run_inputs(const ProjectOptions& o, const std::vector<std::string>& files,
                          const std::string& model_hash) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const auto stamp = fs::last_write_time(exe, ec).time_since_epoch().count();
  std::vector<std::string> set = o.set;
  std::sort(set.begin(), set.end());
  nlohmann::json j = {
      {"rodforge", exe.string() + ":" + std::to_string(fs::file_size(exe, ec)) + ":" + std::to_string(stamp)},
      {"project", fs::absolute(o.project_path).lexically_normal().string()},
      {"set", set},
      {"outputs", o.outputs},
      {"model_hash", model_hash},
      {"files", nlohmann::json::object()}};
  for (const std::string& f : files)
    j["files"][fs::absolute(f).lexically_normal().string()] = exporter::file_content_hash(f);
  return j;
}

/// The exit code of the finished run in `out_dir` (summary.json converged or failed, not interrupted) when it
/// solved the model whose hash (exporter::model_content_hash) is `model_hash` and was asked for the same
/// outputs; nullopt otherwise.
std::optional<int> finished_run_of(const std::string& out_dir, const std::string& model_hash,
                                   const std::vector<std::string>& outputs) {
  const nlohmann::json summary = read_json_file(fs::path(out_dir) / "summary.json");
  const nlohmann::json inputs = read_json_file(fs::path(out_dir) / "model" / "inputs.json");
  if (!summary.is_object() || !inputs.is_object()) return std::nullopt;
  const std::string status = summary.value("status", "");
  if (status != "converged" && status != "failed") return std::nullopt;
  if (!summary.contains("model") || !summary["model"].is_object() || summary["model"].value("hash", "") != model_hash)
    return std::nullopt;
  if (!inputs.contains("outputs") || inputs["outputs"] != nlohmann::json(outputs)) return std::nullopt;
  return status == "converged" ? kOk : kSolveFailed;
}

/// `run --reuse` before building: the results in OUT are kept when every input of their run is unchanged
/// (inputs.json: the program, the project, the overrides, the outputs, the files' contents). Hashing the
/// files costs far less than importing them.
std::optional<int> reuse_unchanged_inputs(const ProjectOptions& o) {
  const fs::path record = fs::path(o.out_dir) / "model" / "inputs.json";
  const nlohmann::json before = read_json_file(record);
  if (!before.is_object() || !before.contains("files") || !before["files"].is_object()) return std::nullopt;
  std::vector<std::string> files;
  for (const auto& f : before["files"].items()) files.push_back(f.key());
  const nlohmann::json now = run_inputs(o, files, before.value("model_hash", ""));
  if (now != before) return std::nullopt;
  return finished_run_of(o.out_dir, before.value("model_hash", ""), o.outputs);
}

}  // namespace

tagging::ResolvedProject resolve_input(const std::string& path, const std::map<std::string, double>& values,
                                       bool allow_large, const std::string& out_dir, DiagnosticSink& sink,
                                       solver::Model* compiled, const std::string* text) {
  tagging::ResolveOptions ro;
  ro.parameter_overrides = values;
  tagging::ResolvedProject project;
  if (text) {
    project = is_model_text(*text) ? read_model_with_values(*text, path, values, sink)
                                   : tagging::resolve_project_text(*text, path, ro, sink);
    project.input_files.erase(std::remove(project.input_files.begin(), project.input_files.end(), path),
                              project.input_files.end());  // no file of that name was read
  } else {
    // A missing file or a folder is said to be one, not read as an empty file (the library reaches here unchecked).
    if (const std::string problem = regular_file_problem(path); !problem.empty()) {
      sink.error(SourceLoc{path}, "cannot read '" + path + "': " + problem);
      project.file = path;
      return project;
    }
    const std::string content = read_text(path);
    project = is_model_text(content) ? read_model_with_values(content, path, values, sink)
                                     : tagging::resolve_project(path, ro, sink);
  }
  if (!sink.has_errors()) check_run_fits(project.spec, {allow_large, out_dir}, sink);  // before compiling
  if (sink.has_errors()) return project;
  solver::Model m = model::compile_model(project.spec, sink);
  if (compiled) *compiled = std::move(m);
  return project;
}

bool is_project_file(const std::string& path) {
  if (!regular_file_problem(path).empty()) return false;  // a FIFO would block here; the reader names it
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && (root["parameters"] || root["geometry"] || root["parts"]);
  } catch (...) {
    return false;  // the model reader reports what is wrong with it
  }
}

int run_validate_project(const std::string& path, bool allow_large) {
  ProjectOptions o;
  o.project_path = path;
  o.allow_large = allow_large;
  tagging::ResolvedProject project;
  if (!resolve(o, project)) return kInputError;
  std::cout << path << ": valid project (" << project.spec.beams.size() << " beams, " << project.spec.bodies.size()
            << " rigid bodies, " << project.spec.joints.size() << " joints, " << project.spec.supports.size()
            << " supports, " << project.spec.loads.size() << " loads)\n";
  return kOk;
}

int run_build_project(const ProjectOptions& o) {
  tagging::ResolvedProject project;
  if (!resolve(o, project)) return kInputError;
  return write_built_project(project, o.out_dir, o.quiet);
}

int write_built_project(tagging::ResolvedProject& project, const std::string& out_dir, bool quiet, bool output_locked,
                        const std::string& header) {
  const fs::path target(out_dir);
  if (const std::string input = input_among_outputs(
          project.input_files, {target / "model.yaml", target / "choices.txt", target / "parts", target / "bodies"});
      !input.empty()) {
    std::cerr << "rodforge build: writing into '" << out_dir << "' would overwrite the input '" << input
              << "' (the build writes model.yaml, choices.txt, parts/ and bodies/ there); choose another output "
                 "folder; nothing written\n";
    return kInputError;
  }
  std::optional<OutputLock> lock;
  if (!output_locked) {
    std::string error;
    lock = lock_output_folder(out_dir, error);
    if (!lock) {
      std::cerr << "rodforge build: " << error << "\n";
      return kOutputError;
    }
  }
  try {
    const fs::path out(out_dir);
    exporter::ensure_directory(out);
    for (const auto& [name, b] : project.beams) {
      const fs::path dir = out / "parts" / name;
      exporter::ensure_directory(dir);
      exporter::write_file_atomically(dir / "stations.csv", exporter::stations_csv(b));
      exporter::write_file_atomically(dir / "outline.svg", exporter::outline_svg(b));
    }
    write_surfaces(project, out);
    std::ostringstream choices;
    for (const auto& c : project.choices) choices << c << "\n";
    exporter::write_file_atomically(out / "choices.txt", choices.str());
    model::WriteSpecOptions wo;
    wo.base_dir = out.string();
    wo.header = {!header.empty() ? header
                 : project.beams.empty() && project.surfaces.empty() && !is_project_file(project.file)
                     ? "Written by `rodforge run " + fs::path(project.file).filename().string() +
                           "` with its --set values (rodforge solve runs it; edit freely)"
                     : "Written by `rodforge build " + fs::path(project.file).filename().string() +
                           "`: the project resolved into an explicit model (rodforge solve runs it; edit freely)"};
    exporter::write_file_atomically(out / "model.yaml", model::write_spec(project.spec, wo));
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge build: " << e.what() << "\n";
    return kOutputError;
  }
  if (!quiet) {
    for (const auto& c : project.choices) std::cerr << "  " << c << "\n";
    std::cerr << "wrote " << (fs::path(out_dir) / "model.yaml").string() << "\n";
  }
  return kOk;
}

int run_project(const ProjectOptions& o) {
  std::string error;
  std::optional<OutputLock> lock;
  if (o.reuse && fs::exists(fs::path(o.out_dir) / "model" / "inputs.json")) {
    lock = lock_output_folder(o.out_dir, error);
    if (!lock) {
      std::cerr << "rodforge run: " << error << "\n";
      return kOutputError;
    }
    if (const std::optional<int> rc = reuse_unchanged_inputs(o)) {
      if (!o.quiet)
        std::cerr << "rodforge: results of the same model kept (its inputs unchanged): " << o.out_dir << "\n";
      return *rc;
    }
  }
  tagging::ResolvedProject project;
  if (!resolve(o, project)) return kInputError;
  // OUT is locked once, for the build into OUT/model/ and the solve into OUT: the results always belong to
  // the model beside them.
  if (!lock) lock = lock_output_folder(o.out_dir, error);
  if (!lock) {
    std::cerr << "rodforge run: " << error << "\n";
    return kOutputError;
  }
  const fs::path model_dir = fs::path(o.out_dir) / "model";
  const fs::path model_file = model_dir / "model.yaml";
  if (const int rc = write_built_project(project, model_dir.string(), o.quiet, true, o.header); rc != kOk) return rc;
  // The model's hash covers the files it refers to (profile tables, surface meshes), and so do the inputs.
  const std::vector<std::string> referenced = model::referenced_files(project.spec);
  const std::string model_hash = exporter::model_content_hash(model_file, referenced);
  std::vector<std::string> inputs = project.input_files;
  for (const std::string& f : referenced)
    if (std::find(inputs.begin(), inputs.end(), f) == inputs.end()) inputs.push_back(f);
  const std::optional<int> kept = o.reuse ? finished_run_of(o.out_dir, model_hash, o.outputs) : std::nullopt;
  // Recorded before the solve, and again when the results are kept, so that the next --reuse of unchanged
  // inputs needs no build.
  try {
    exporter::write_file_atomically(model_dir / "inputs.json", run_inputs(o, inputs, model_hash).dump(2) + "\n");
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge run: " << e.what() << "\n";
    return kOutputError;
  }
  if (kept) {
    if (!o.quiet) std::cerr << "rodforge: results of the same model kept: " << o.out_dir << "\n";
    return *kept;
  }
  SolveOptions solve;
  solve.model_path = model_file.string();
  solve.out_dir = o.out_dir;
  solve.quiet = o.quiet;
  solve.output_locked = true;
  solve.output_used_before = lock->used_before();
  solve.allow_large = o.allow_large;
  solve.outputs = o.outputs;
  solve.control = o.control;
  solve.inputs = o.inputs;
  solve.realtime = o.realtime;
  return run_solve(solve);
}

}  // namespace rf::cli
