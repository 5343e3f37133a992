// cli/run_export.cpp — reload a run's model and tables, then feed the stored frames to a ResultWriter
// that writes only the requested formats.
#include "cli/run_export.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run_solve.hpp"
#include "exporter/result_writer.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"

namespace rf::cli {
namespace fs = std::filesystem;
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string r;
  for (const auto& s : v) r += (r.empty() ? "" : ", ") + s;
  return r;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  std::istringstream is(line);
  while (std::getline(is, cur, ',')) f.push_back(cur);
  return f;
}

// Streams the steps of nodes.csv and elements.csv (rows grouped by step, nodes and elements in model order).
class TableReader {
 public:
  TableReader(const fs::path& nodes, const fs::path& elements, const solver::Model& m)
      : m_(m), nodes_(nodes), elements_(elements) {
    if (!nodes_) throw std::runtime_error("cannot read '" + nodes.string() + "'");
    std::string header;
    std::getline(nodes_, header);
    // Dynamics appends velocities and accelerations, which re-export does not need.
    static const std::string kPoses = "step,time,node,x,y,z,qw,qx,qy,qz";
    if (header != kPoses && header != kPoses + ",vx,vy,vz,wx,wy,wz,ax,ay,az,alpha_x,alpha_y,alpha_z")
      throw std::runtime_error("'" + nodes.string() + "' has an unexpected header");
    columns_ = header == kPoses ? 10 : 22;
    if (elements_) std::getline(elements_, header);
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
        throw std::runtime_error("tables/nodes.csv is truncated");
      }
      const auto f = split(line);
      // (a row's trailing empty rate fields are not counted by split)
      if (f.size() != static_cast<size_t>(columns_) && !(columns_ > 10 && f.size() >= 10))
        throw std::runtime_error("tables/nodes.csv: bad row '" + line + "'");
      step = std::stoi(f[0]);
      time = std::stod(f[1]);
      X_[n].p = Vec3(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
      X_[n].R = Quat(std::stod(f[6]), std::stod(f[7]), std::stod(f[8]), std::stod(f[9])).normalized().toRotationMatrix();
    }
    have_elements = false;
    if (elements_ && m_.n_elements > 0) {
      const auto pos = elements_.tellg();
      if (std::getline(elements_, line) && !line.empty() && std::stoi(split(line)[0]) == step) {
        for (int e = 0; e < m_.n_elements; ++e) {
          if (e > 0 && !std::getline(elements_, line)) throw std::runtime_error("tables/elements.csv is truncated");
          const auto f = split(line);
          if (f.size() != 16) throw std::runtime_error("tables/elements.csv: bad row '" + line + "'");
          for (int k = 0; k < 6; ++k) strain_[e][k] = std::stod(f[4 + k]), stress_[e][k] = std::stod(f[10 + k]);
        }
        have_elements = true;
      } else {
        elements_.clear();
        elements_.seekg(pos);
      }
    }
    return true;
  }
  std::vector<SE3> X_;
  std::vector<Vec6> strain_, stress_;

 private:
  const solver::Model& m_;
  int columns_ = 10;
  std::ifstream nodes_, elements_;
};

}  // namespace

const std::vector<std::string>& export_formats() {
  static const std::vector<std::string> f = {"vtk", "glb", "gltf", "stl", "obj", "ply", "3mf", "csv", "report", "png"};
  return f;
}

int run_export(const ExportOptions& opt) {
  // ---- formats
  for (const auto& f : opt.formats) {
    bool ok = false;
    for (const auto& k : export_formats()) ok |= (k == f);
    if (!ok) {
      std::cerr << "rodforge: unknown format '" << f << "' (formats: " << join(export_formats()) << ")\n";
      return kInputError;
    }
  }
  if (opt.formats.empty()) {
    std::cerr << "rodforge: no --format given (formats: " << join(export_formats()) << ")\n";
    return kInputError;
  }
  if (opt.frames != "all" && opt.frames != "last") {
    std::cerr << "rodforge: --frames must be 'all' or 'last', not '" << opt.frames << "'\n";
    return kInputError;
  }
  // ---- the run and its model
  const fs::path in = opt.results_dir;
  const fs::path summary_path = in / "summary.json";
  nlohmann::json summary;
  {
    std::ifstream s(summary_path);
    if (!s) {
      std::cerr << "rodforge: no results in '" << in.string() << "': " << summary_path.string()
                << " not found (run `rodforge solve MODEL -o " << in.string() << "` first)\n";
      return kInputError;
    }
    try {
      s >> summary;
    } catch (const std::exception& e) {
      std::cerr << "rodforge: '" << summary_path.string() << "' is not valid JSON: " << e.what() << "\n";
      return kInputError;
    }
  }
  const auto& jm = summary.value("model", nlohmann::json::object());
  std::string model_file = jm.value("absolute_file", jm.value("file", std::string()));
  if (!fs::exists(model_file)) model_file = jm.value("file", std::string());
  const std::string recorded = jm.value("hash", std::string());
  if (model_file.empty() || !fs::exists(model_file)) {
    std::cerr << "rodforge: the model file of these results, '" << jm.value("file", std::string())
              << "', no longer exists; solve again\n";
    return kInputError;
  }
  const std::string now = exporter::file_content_hash(model_file);
  if (recorded.empty() || recorded != now) {
    std::cerr << "rodforge: the results in '" << in.string() << "' are from an older or changed model: '" << model_file
              << "' has changed since it was solved (hash " << (recorded.empty() ? "not recorded" : recorded)
              << ", now " << now << "); solve it again\n";
    return kInputError;
  }
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec(model_file, sink);
  solver::Model model;
  if (!sink.has_errors()) model = model::compile_model(spec, sink);
  if (sink.has_errors()) {
    std::cerr << sink.format_all() << "rodforge: the model '" << model_file << "' does not compile any more\n";
    return kInputError;
  }
  if (jm.value("nodes", -1) != model.n_nodes || jm.value("elements", -1) != model.n_elements) {
    std::cerr << "rodforge: the results in '" << in.string() << "' do not match the model '" << model_file
              << "' (node or element counts differ); solve it again\n";
    return kInputError;
  }
  // ---- what to write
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
  const fs::path skin_file = in / "geometry" / "skin.rfskin";
  try {
    if (fs::exists(skin_file)) {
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
      w.skin = skin;
    }
  } catch (const std::exception& e) {
    std::cerr << "rodforge: " << e.what() << "\n";
    return kInputError;
  }
  const fs::path out = opt.out_dir.empty() ? in : fs::path(opt.out_dir);
  std::error_code ec;
  const bool same = fs::exists(out) && fs::equivalent(out, in, ec);
  w.save_skin = !same;
  w.contract_tables = !same;  // never rewrite the stored results being read

  exporter::RunSummary run;
  run.status = summary.value("status", std::string("converged"));
  run.analysis = summary.value("analysis", std::string("static"));
  run.message = summary.value("message", std::string());
  run.model_file = jm.value("file", model_file);
  run.model_hash = recorded;
  run.steps = summary.value("steps", 0);
  run.rejected_steps = summary.value("rejected_steps", 0);
  run.newton_iterations = summary.value("newton_iterations", 0);
  run.load_factor = summary.value("load_factor", 0.0);
  run.wall_seconds = summary.value("wall_seconds", 0.0);
  run.output_points = spec.outputs.points;
  for (const auto& s : spec.supports) run.support_points.push_back(s.point);
  if (summary.contains("warnings"))
    for (const auto& x : summary["warnings"]) run.warnings.push_back(x.get<std::string>());
  try {
    TableReader tables(in / "tables" / "nodes.csv", in / "tables" / "elements.csv", model);
    exporter::ResultWriter writer(model, out, w);
    int step = 0, frames = 0;
    double time = 0.0;
    bool have_elem = false;
    std::vector<SE3> last_X;
    while (tables.next(step, time, have_elem)) {
      exporter::FrameData f;
      f.step = step;
      f.time = time;
      f.X_WN = &tables.X_;
      if (have_elem) f.elem_strain = &tables.strain_, f.elem_stress = &tables.stress_;
      writer.write_frame(f);
      ++frames;
      last_X = tables.X_;
    }
    if (frames == 0) throw std::runtime_error("tables/nodes.csv holds no step");
    run.X_WN = last_X;
    // Reactions back to node body frames, as the solver reports them.
    if (summary.contains("reactions")) {
      run.reactions = Eigen::VectorXd::Zero(6 * model.n_nodes);
      for (const auto& p : model.points) {
        if (!summary["reactions"].contains(p.name)) continue;
        const auto& r = summary["reactions"][p.name];
        const Vec3 fo(r["force"][0].get<double>(), r["force"][1].get<double>(), r["force"][2].get<double>());
        const Vec3 mo(r["moment"][0].get<double>(), r["moment"][1].get<double>(), r["moment"][2].get<double>());
        const Mat3& R = last_X[p.node].R;
        run.reactions.segment<3>(6 * p.node) = R.transpose() * fo;
        run.reactions.segment<3>(6 * p.node + 3) = R.transpose() * mo;
      }
    }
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
