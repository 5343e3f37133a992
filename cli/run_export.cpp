// cli/run_export.cpp — reload a run's model and tables, then feed the stored frames to a ResultWriter
// that writes only the requested formats.
#include "cli/run_export.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/output_folder.hpp"
#include "cli/run_solve.hpp"
#include "common/csv_row.hpp"
#include "common/regular_file.hpp"
#include "exporter/read_modes.hpp"
#include "exporter/result_writer.hpp"
#include "exporter/write_modes.hpp"
#include "model/compile_model.hpp"
#include "model/referenced_files.hpp"
#include "model/spec.hpp"

namespace rf::cli {
namespace fs = std::filesystem;
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string r;
  for (const auto& s : v) r += (r.empty() ? "" : ", ") + s;
  return r;
}

// Streams the steps of nodes.csv and elements.csv (rows grouped by step, nodes and elements in model order).
// Every problem is a std::runtime_error naming the table and its line.
class TableReader {
 public:
  TableReader(const fs::path& nodes, const fs::path& elements, const solver::Model& m)
      : m_(m), nodes_path_(nodes.string()), elements_path_(elements.string()) {
    if (const std::string problem = regular_file_problem(nodes); !problem.empty())
      throw std::runtime_error("cannot read '" + nodes_path_ + "': " + problem);
    nodes_.open(nodes);
    if (regular_file_problem(elements).empty()) elements_.open(elements);  // optional; never a FIFO or device
    if (!nodes_) throw std::runtime_error("cannot read '" + nodes_path_ + "'");
    std::string header;
    std::getline(nodes_, header);
    nodes_line_ = 1;
    // Dynamics appends velocities and accelerations, which re-export does not need.
    static const std::string kPoses = "step,time,node,x,y,z,qw,qx,qy,qz";
    if (header != kPoses && header != kPoses + ",vx,vy,vz,wx,wy,wz,ax,ay,az,alpha_x,alpha_y,alpha_z")
      throw std::runtime_error(nodes_path_ + ":1: unexpected header; expected '" + kPoses + "'");
    columns_ = header == kPoses ? 10 : 22;
    if (elements_) {
      std::getline(elements_, header);
      elements_line_ = 1;
      // Tables with the fibre columns have 20 fields (their four may be empty); older ones, 16.
      element_columns_ = header.find(",fibre_strain_max") != std::string::npos ? 20 : 16;
    }
    X_.resize(m.n_nodes);
    strain_.resize(m.n_elements);
    stress_.resize(m.n_elements);
  }
  // Reads the next step; false at the end.
  bool next(int& step, double& time, bool& have_elements) {
    std::string line;
    for (int n = 0; n < m_.n_nodes; ++n) {
      if (!std::getline(nodes_, line) || line.empty()) {
        if (n == 0) return false;
        throw std::runtime_error(nodes_path_ + ":" + std::to_string(nodes_line_) + ": the table ends within step " +
                                 std::to_string(step) + ", after " + std::to_string(n) + " of its " +
                                 std::to_string(m_.n_nodes) + " node rows (truncated)");
      }
      ++nodes_line_;
      const auto f = split_csv_row(line);
      const Place at{nodes_path_, nodes_line_};
      if (f.size() != static_cast<size_t>(columns_))
        throw std::runtime_error(at.str() + ": expected " + std::to_string(columns_) + " fields, got " +
                                 std::to_string(f.size()) + " (truncated or edited?)");
      const int row_step = whole_number(f[0], at, "step");
      if (n > 0 && row_step != step)
        throw std::runtime_error(at.str() + ": step " + f[0] + " where step " + std::to_string(step) +
                                 " still has nodes to list");
      step = row_step;
      if (f[2] != m_.node_name[n])
        throw std::runtime_error(at.str() + ": node '" + f[2] + "' where the model's node " + std::to_string(n) +
                                 ", '" + m_.node_name[n] + "', comes (the table belongs to another model?)");
      time = number(f[1], at, "time");
      X_[n].p = Vec3(number(f[3], at, "x"), number(f[4], at, "y"), number(f[5], at, "z"));
      const Quat q(number(f[6], at, "qw"), number(f[7], at, "qx"), number(f[8], at, "qy"), number(f[9], at, "qz"));
      if (!(q.norm() > 0.5)) throw std::runtime_error(at.str() + ": the quaternion is not a rotation");
      X_[n].R = q.normalized().toRotationMatrix();
    }
    have_elements = false;
    if (elements_ && m_.n_elements > 0) {
      const auto pos = elements_.tellg();
      const int line_before = elements_line_;
      if (std::getline(elements_, line) && !line.empty() && split_csv_row(line)[0] == std::to_string(step)) {
        for (int e = 0; e < m_.n_elements; ++e) {
          if (e > 0 && !std::getline(elements_, line))
            throw std::runtime_error(elements_path_ + ":" + std::to_string(elements_line_) +
                                     ": the table ends within step " + std::to_string(step) + " (truncated)");
          ++elements_line_;
          const auto f = split_csv_row(line);
          const Place at{elements_path_, elements_line_};
          if (f.size() != static_cast<size_t>(element_columns_))
            throw std::runtime_error(at.str() + ": expected " + std::to_string(element_columns_) + " fields, got " +
                                     std::to_string(f.size()) + " (truncated or edited?)");
          for (int k = 0; k < 6; ++k) {
            strain_[e][k] = number(f[4 + k], at, "strain");
            stress_[e][k] = number(f[10 + k], at, "stress");
          }
        }
        have_elements = true;
      } else {
        elements_.clear();
        elements_.seekg(pos);
        elements_line_ = line_before;
      }
    }
    return true;
  }
  std::vector<SE3> X_;
  std::vector<Vec6> strain_, stress_;

 private:
  struct Place {
    const std::string& file;
    int line;
    std::string str() const { return file + ":" + std::to_string(line); }
  };
  static double number(const std::string& text, const Place& at, const char* column) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
      throw std::runtime_error(at.str() + ": " + column + " '" + text + "' is not a number");
    return v;
  }
  static int whole_number(const std::string& text, const Place& at, const char* column) {
    const double v = number(text, at, column);
    if (!(v >= 0 && v < 2e9) || v != std::floor(v))
      throw std::runtime_error(at.str() + ": " + column + " '" + text + "' is not a whole number");
    return static_cast<int>(v);
  }

  const solver::Model& m_;
  std::string nodes_path_, elements_path_;
  int columns_ = 10;
  int element_columns_ = 16;
  int nodes_line_ = 0, elements_line_ = 0;
  std::ifstream nodes_, elements_;
};

}  // namespace

const std::vector<std::string>& export_formats() {
  static const std::vector<std::string> f = {"vtk", "glb", "gltf", "stl", "obj", "ply", "3mf", "csv", "report", "png"};
  return f;
}

namespace {

// The --format and --frames values; prints the error and returns false when one is unknown.
bool check_options(const ExportOptions& opt) {
  for (const auto& f : opt.formats) {
    bool ok = false;
    for (const auto& k : export_formats()) ok |= (k == f);
    if (!ok) {
      std::cerr << "rodforge: unknown format '" << f << "' (formats: " << join(export_formats()) << ")\n";
      return false;
    }
  }
  if (opt.formats.empty()) {
    std::cerr << "rodforge: no --format given (formats: " << join(export_formats()) << ")\n";
    return false;
  }
  if (opt.frames != "all" && opt.frames != "last") {
    std::cerr << "rodforge: --frames must be 'all' or 'last', not '" << opt.frames << "'\n";
    return false;
  }
  return true;
}

// A results folder's summary.json and the model it was solved from, recompiled.
struct StoredRun {
  nlohmann::json summary;
  std::string model_file;     // as found now (absolute when it still exists there)
  std::string recorded_hash;  // the model's content hash at solve time
  model::Spec spec;
  solver::Model model;
};

// Reads summary.json; prints the error and returns false when it is missing or not JSON.
bool read_summary(const fs::path& in, nlohmann::json& summary) {
  const fs::path summary_path = in / "summary.json";
  if (const std::string problem = regular_file_problem(summary_path);
      !problem.empty() && problem != "no such file") {
    std::cerr << "rodforge: cannot read '" << summary_path.string() << "': " << problem << "\n";
    return false;
  }
  std::ifstream s(summary_path);
  if (!s) {
    std::cerr << "rodforge: no results in '" << in.string() << "': " << summary_path.string()
              << " not found (run `rodforge solve MODEL -o " << in.string() << "` first)\n";
    return false;
  }
  try {
    s >> summary;
  } catch (const std::exception& e) {
    std::cerr << "rodforge: '" << summary_path.string() << "' is not valid JSON: " << e.what() << "\n";
    return false;
  }
  return true;
}

// Loads the run in `in` and recompiles its model, refusing a model that changed since the solve; prints
// the error and returns false.
bool load_stored_run(const fs::path& in, StoredRun& r) {
  if (!read_summary(in, r.summary)) return false;
  const auto& jm = r.summary.value("model", nlohmann::json::object());
  r.model_file = jm.value("absolute_file", jm.value("file", std::string()));
  if (!fs::exists(r.model_file)) r.model_file = jm.value("file", std::string());
  r.recorded_hash = jm.value("hash", std::string());
  if (r.model_file.empty() || !fs::exists(r.model_file)) {
    std::cerr << "rodforge: the model file of these results, '" << jm.value("file", std::string())
              << "', no longer exists; solve again\n";
    return false;
  }
  if (const std::string problem = regular_file_problem(r.model_file); !problem.empty()) {
    std::cerr << "rodforge: the model file of these results, '" << r.model_file << "', cannot be read: " << problem
              << "\n";
    return false;
  }
  // The hash covers the files the model refers to (exporter::model_content_hash): read the model for them. A
  // model that no longer reads has changed, which the message below says before its errors.
  DiagnosticSink sink;
  r.spec = model::read_spec(r.model_file, sink);
  const std::string now = sink.has_errors()
                              ? exporter::file_content_hash(r.model_file)
                              : exporter::model_content_hash(r.model_file, model::referenced_files(r.spec));
  if (r.recorded_hash.empty() || r.recorded_hash != now) {
    std::cerr << "rodforge: the results in '" << in.string() << "' are from an older or changed model: '"
              << r.model_file << "' has changed since it was solved (hash "
              << (r.recorded_hash.empty() ? "not recorded" : r.recorded_hash) << ", now " << now
              << "); solve it again\n";
    return false;
  }
  if (!sink.has_errors()) r.model = model::compile_model(r.spec, sink);
  if (sink.has_errors()) {
    std::cerr << sink.format_all() << "rodforge: the model '" << r.model_file << "' does not compile any more\n";
    return false;
  }
  if (jm.value("nodes", -1) != r.model.n_nodes || jm.value("elements", -1) != r.model.n_elements) {
    std::cerr << "rodforge: the results in '" << in.string() << "' do not match the model '" << r.model_file
              << "' (node or element counts differ); solve it again\n";
    return false;
  }
  return true;
}

// The outputs the formats ask for; the stored skin comes later.
exporter::WriterOptions writer_options(const ExportOptions& opt, const model::Spec& spec) {
  exporter::WriterOptions w;
  auto has = [&](const char* f) {
    for (const auto& x : opt.formats)
      if (x == f) return true;
    return false;
  };
  w.tables = has("csv");
  w.vtk = has("vtk");
  w.animation = has("glb");
  w.report = has("report") || has("png");  // png: the plots as SVG and PNG, and the report
  w.png_plots = has("png") || spec.outputs.png_plots;
  for (const char* f : {"stl", "obj", "ply", "3mf", "gltf", "glb"})
    if (has(f)) w.mesh_formats.push_back(f);
  w.meshes_last_frame_only = opt.frames == "last";
  w.points = spec.outputs.points;
  return w;
}

// geometry/skin.rfskin of the run, checked against the model; null when there is none. Throws
// std::runtime_error when it is unreadable or does not match.
std::shared_ptr<const exporter::Skin> load_stored_skin(const fs::path& skin_file, const solver::Model& model) {
  if (!fs::exists(skin_file)) return nullptr;
  auto skin = std::make_shared<exporter::Skin>(exporter::load_skin(skin_file));
  for (const auto& p : skin->parts)
    for (int t : p.v_target)
      if (p.kind == exporter::SkinPart::Kind::Static
              ? t != -1
              : t < 0 || t >= (p.kind == exporter::SkinPart::Kind::Rigid ? model.n_nodes : model.n_elements))
        throw std::runtime_error("skin '" + skin_file.string() + "' does not match the model");
  for (const auto& p : skin->parts)
    for (int n : p.v_blend_node)
      if (n < exporter::kBlendGround || n >= model.n_nodes)
        throw std::runtime_error("skin '" + skin_file.string() + "' does not match the model");
  return skin;
}

// The run summary as summary.json recorded it (final poses and reactions come with the frames).
exporter::RunSummary stored_summary(const StoredRun& r) {
  const nlohmann::json& summary = r.summary;
  const auto& jm = summary.value("model", nlohmann::json::object());
  exporter::RunSummary run;
  run.status = summary.value("status", std::string("converged"));
  run.analysis = summary.value("analysis", std::string("static"));
  run.message = summary.value("message", std::string());
  run.model_file = jm.value("file", r.model_file);
  run.model_hash = r.recorded_hash;
  run.steps = summary.value("steps", 0);
  run.rejected_steps = summary.value("rejected_steps", 0);
  run.newton_iterations = summary.value("newton_iterations", 0);
  run.load_factor = summary.value("load_factor", 0.0);
  run.wall_seconds = summary.value("wall_seconds", 0.0);
  run.output_points = r.spec.outputs.points;
  for (const auto& s : r.spec.supports) run.support_points.push_back(s.point);
  if (summary.contains("warnings"))
    for (const auto& x : summary["warnings"]) run.warnings.push_back(x.get<std::string>());
  return run;
}

// summary.json's reactions (world axes) back to node body frames at the final poses, as the solver reports them.
void stored_reactions(const nlohmann::json& summary, const solver::Model& model, exporter::RunSummary& run) {
  if (!summary.contains("reactions")) return;
  run.reactions = Eigen::VectorXd::Zero(6 * model.n_nodes);
  for (const auto& p : model.points) {
    if (!summary["reactions"].contains(p.name)) continue;
    const auto& r = summary["reactions"][p.name];
    const Vec3 fo(r["force"][0].get<double>(), r["force"][1].get<double>(), r["force"][2].get<double>());
    const Vec3 mo(r["moment"][0].get<double>(), r["moment"][1].get<double>(), r["moment"][2].get<double>());
    const Mat3& R = run.X_WN[p.node].R;
    run.reactions.segment<3>(6 * p.node) = R.transpose() * fo;
    run.reactions.segment<3>(6 * p.node + 3) = R.transpose() * mo;
  }
}

// Feeds every stored step of the tables to the writer; returns the number of frames, run.X_WN gets the last.
// A modal run's modes as summary.json and the tables hold them, about the stored state X_WN; nullopt for a run
// without modes (another analysis, or a modal analysis that failed).
std::optional<solver::ModalResult> stored_modes(const fs::path& in, const nlohmann::json& summary,
                                                const solver::Model& model, const std::vector<SE3>& X_WN) {
  if (summary.value("analysis", std::string()) != "modal" || !summary.contains("modes")) return std::nullopt;
  const nlohmann::json& j = summary["modes"];
  solver::ModalResult r;
  r.modes = exporter::read_modes(in / "tables", model, X_WN);
  if (static_cast<int>(r.modes.size()) != j.value("count", -1))
    throw std::runtime_error("tables/modes.csv holds " + std::to_string(r.modes.size()) + " modes, summary.json " +
                             std::to_string(j.value("count", -1)));
  r.n_free = j.value("n_free", 0);
  r.n_dof = j.value("n_dof", 0);
  r.redundant_constraints = j.value("redundant_constraints", 0);
  r.dense = j.value("method", std::string()) == "dense";
  r.damped = j.value("damped", false);
  r.iterations = j.value("iterations", 0);
  r.residual = j.value("residual", 0.0);
  r.asymmetry = j.value("asymmetry", 0.0);
  return r;
}

int feed_frames(TableReader& tables, exporter::ResultWriter& writer, exporter::RunSummary& run) {
  int step = 0, frames = 0;
  double time = 0.0;
  bool have_elem = false;
  while (tables.next(step, time, have_elem)) {
    exporter::FrameData f;
    f.step = step;
    f.time = time;
    f.X_WN = &tables.X_;
    if (have_elem) f.elem_strain = &tables.strain_, f.elem_stress = &tables.stress_;
    writer.write_frame(f);
    ++frames;
    run.X_WN = tables.X_;
  }
  if (frames == 0) throw std::runtime_error("tables/nodes.csv holds no step");
  return frames;
}

}  // namespace

int run_export(const ExportOptions& opt) {
  if (!check_options(opt)) return kInputError;
  const fs::path in = opt.results_dir;
  StoredRun stored;
  if (!load_stored_run(in, stored)) return kInputError;
  const solver::Model& model = stored.model;
  exporter::WriterOptions w = writer_options(opt, stored.spec);
  try {
    w.skin = load_stored_skin(in / "geometry" / "skin.rfskin", model);
  } catch (const std::exception& e) {
    std::cerr << "rodforge: " << e.what() << "\n";
    return kInputError;
  }
  const fs::path out = opt.out_dir.empty() ? in : fs::path(opt.out_dir);
  std::string lock_error;
  const std::optional<OutputLock> lock = lock_output_folder(out.string(), lock_error);
  if (!lock) {
    std::cerr << "rodforge export: " << lock_error << "\n";
    return kOutputError;
  }
  std::error_code ec;
  const bool same = fs::exists(out) && fs::equivalent(out, in, ec);
  w.save_skin = !same;
  w.contract_tables = !same;  // never rewrite the stored results being read
  w.step_tables = false;      // energies and joint forces are not among the stored results
  exporter::RunSummary run = stored_summary(stored);
  std::optional<solver::ModalResult> modes;
  try {
    // Check first, write after: a truncated or edited table must not leave half the formats rewritten.
    {
      TableReader check(in / "tables" / "nodes.csv", in / "tables" / "elements.csv", model);
      int step = 0;
      double time = 0.0;
      bool have_elem = false;
      int frames = 0;
      while (check.next(step, time, have_elem)) ++frames;
      if (frames == 0) throw std::runtime_error("tables/nodes.csv holds no step");
      // A modal run's one frame is the state its modes are about.
      modes = stored_modes(in, stored.summary, model, check.X_);
    }
    TableReader tables(in / "tables" / "nodes.csv", in / "tables" / "elements.csv", model);
    exporter::ResultWriter writer(model, out, w, exporter::output_families(w));
    const int frames = feed_frames(tables, writer, run);
    stored_reactions(stored.summary, model, run);
    if (modes) {
      run.modes = &*modes;
      run.modes_about = stored.summary["modes"].value("about", std::string("reference"));
      if (w.tables && !same) {
        exporter::write_modes_table(out / "tables" / "modes.csv", *modes);
        exporter::write_mode_shapes_table(out / "tables" / "mode_shapes.csv", model, run.X_WN, *modes);
      }
      if (w.vtk) exporter::write_mode_series(out, model, run.X_WN, *modes);
      if (w.animation) exporter::write_mode_animations(out, model, run.X_WN, *modes, writer.skin());
    }
    // The analysis's results that are not frames: a linear model's files and summary.json's objects.
    if (stored.summary.contains("linear")) {
      if (!same && fs::is_directory(in / "linear")) {
        fs::create_directories(out / "linear");
        fs::copy(in / "linear", out / "linear", fs::copy_options::overwrite_existing | fs::copy_options::recursive);
      }
      run.linear = stored.summary["linear"].dump();
    }
    if (stored.summary.contains("realtime")) run.realtime = stored.summary["realtime"].dump();
    writer.finish(run);
    if (!opt.quiet)
      std::cerr << "rodforge: exported " << frames << " frame" << (frames == 1 ? "" : "s") << " as "
                << join(opt.formats) << " to " << out.string() << "\n";
    return kOk;
  } catch (const exporter::OutputError& e) {
    std::cerr << "rodforge: " << e.what() << "\n";
    return kOutputError;
  } catch (const std::runtime_error& e) {
    std::cerr << "rodforge: cannot re-export '" << in.string() << "': " << e.what() << "\n";
    return kInputError;
  }
}

}  // namespace rf::cli
