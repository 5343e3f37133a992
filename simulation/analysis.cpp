// simulation/analysis.cpp — library API: a modal or linearize analysis solved in memory as cli/run_solve.cpp solves it
// (the same state: the reference, or the static equilibrium of about: static), its results as dense arrays.
#include "rodforge/analysis.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "exporter/write_modes.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "simulation/resolve_file.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/state_space.hpp"
#include "solver/static_solver.hpp"

namespace rodforge {

namespace sv = rf::solver;

namespace {

Matrix dense_matrix(const Eigen::MatrixXd& A) {
  Matrix out;
  out.rows = static_cast<int>(A.rows());
  out.cols = static_cast<int>(A.cols());
  out.data.resize(static_cast<size_t>(A.size()));
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols; ++j) out.data[static_cast<size_t>(i) * out.cols + j] = A(i, j);
  return out;
}

Matrix dense_matrix(const Eigen::SparseMatrix<double>& A) { return dense_matrix(Eigen::MatrixXd(A)); }

// The analysis's message without the core's "PREFIX: ", as the CLI reports it.
std::string without_prefix(std::string why, const std::string& prefix) {
  if (why.compare(0, prefix.size(), prefix) == 0) why.erase(0, prefix.size());
  return why;
}

// The file resolved, checked to be of `type`, and the state its analysis is about (run_solve's).
struct AnalysisInput {
  detail::ResolvedFile resolved;
  sv::Model model;
  sv::State about;
  std::string about_what;
};

// What is read: a file, or a Document's text under a name in its base folder; `label` names it in messages.
struct Source {
  std::string label, path;
  std::optional<detail::DocumentYaml> document;
};

Source file_source(const std::string& file) { return Source{file, file, std::nullopt}; }

Source document_source(const Document& model, const std::string& base_dir) {
  return Source{detail::kDocumentLabel, (std::filesystem::path(base_dir) / detail::kDocumentLabel).string(),
                detail::document_yaml(model)};
}

void prepare(const Source& source, const std::map<std::string, double>& set, const Options& options,
             const std::string& type, AnalysisInput& in) {
  const std::string& file = source.label;
  in.resolved =
      detail::resolve_file(source.path, set, options, in.model, source.document ? &*source.document : nullptr);
  const rf::model::Spec& spec = in.resolved.spec;
  if (spec.analysis.type != type)
    throw Error(file + ": " + (type == "modal" ? "modes()" : "linearize()") + " needs 'analysis: {type: " + type +
                "}' (this is a " + spec.analysis.type + " analysis)");
  in.about_what = type == "modal" ? spec.analysis.modal.about : spec.analysis.linearize.about;
  if (in.about_what == "reference") {
    in.about = sv::make_state(in.model);
    return;
  }
  bool found = false;
  const sv::StaticResult r =
      sv::solve_static(in.model, rf::model::static_options(spec.analysis.statics), [&](const sv::StaticStep& s) {
        in.about = *s.state;
        found = true;
      });
  if (!r.converged || !found)
    throw Error(file + ": the static equilibrium (about: static) did not converge: " + r.message);
}

Modes modes_of(const Source& source, const std::map<std::string, double>& set, const Options& options) {
  const std::string& file = source.label;
  AnalysisInput in;
  prepare(source, set, options, "modal", in);
  sv::ModalOptions mo;
  mo.n_modes = in.resolved.spec.analysis.modal.modes;
  sv::ModalResult r;
  try {
    r = sv::modal_analysis(in.model, in.about, mo);
  } catch (const std::exception& e) {  // the state or the model allows no modes, or the eigen solver failed
    throw Error(file + ": modal analysis failed: " + without_prefix(e.what(), "modal_analysis: "));
  }
  Modes out;
  out.about = in.about_what;
  out.node_names = in.model.node_name;
  const int n = in.model.n_nodes;
  for (const sv::Mode& m : r.modes) {
    out.kinds.push_back(sv::mode_kind_name(m.kind));
    out.frequencies.push_back(m.frequency);
    out.damping_ratios.push_back(m.damping_ratio);
    out.damped_frequencies.push_back(m.damped_frequency);
    const std::vector<rf::Vec6> u = rf::exporter::world_mode_shape(in.about.X_WN, m, 0.0);  // mode_shapes.csv's
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 6; ++c) out.shapes.push_back(u[k][c]);
  }
  return out;
}

LinearModel linearize_of(const Source& source, const std::map<std::string, double>& set, const Options& options) {
  const std::string& file = source.label;
  AnalysisInput in;
  prepare(source, set, options, "linearize", in);
  const sv::Model& model = in.model;
  std::vector<sv::LinearInput> inputs;
  std::vector<sv::LinearOutput> outputs;
  sv::StateSpaceModel lm;
  try {
    inputs = rf::model::linear_inputs(in.resolved.spec, model);
    outputs = rf::model::linear_outputs(in.resolved.spec, model);
    lm = sv::linearise(model, in.about, inputs, outputs);
  } catch (const std::invalid_argument& e) {
    throw Error(file + ": linearization failed: " + without_prefix(e.what(), "linearise: "));
  }
  LinearModel out;
  out.about = in.about_what;
  out.M = dense_matrix(lm.M);
  out.Dmp = dense_matrix(lm.D);
  out.K = dense_matrix(lm.K);
  out.Bu = dense_matrix(lm.Bu);
  out.Cz = dense_matrix(lm.Cz);
  out.Cv = dense_matrix(lm.Cv);
  out.C = dense_matrix(lm.C);
  out.D = dense_matrix(lm.Dff);
  out.first_order = lm.first_order;
  out.first_order_note = lm.first_order_note;
  if (lm.first_order) {
    out.A = dense_matrix(lm.A);
    out.B = dense_matrix(lm.B);
  }
  // The names of linear/index.json (exporter/write_linear.cpp): z_k is "NODE DOF" when N's column k is that free dof
  // alone, else "z_k" (its unit that of the dof it mostly is); the rates follow with "_dot".
  static const char* const dof_names[6] = {"translation x", "translation y", "translation z",
                                           "rotation x",    "rotation y",    "rotation z"};
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < lm.n_dof; ++k) {
      double largest = -1.0;
      Eigen::Index free = 0;
      int entries = 0;
      for (Eigen::SparseMatrix<double>::InnerIterator it(lm.N, k); it; ++it, ++entries)
        if (std::abs(it.value()) > largest) largest = std::abs(it.value()), free = it.row();
      const int dof = lm.free_dof[free];
      const bool alone = entries == 1;
      std::string name = alone ? model.node_name[dof / 6] + " " + dof_names[dof % 6] : "z_" + std::to_string(k);
      std::string unit = dof % 6 >= 3 ? "rad" : "m";
      if (pass == 1) name += "_dot", unit += "/s";
      out.state_names.push_back(name);
      out.state_units.push_back(alone ? unit : unit + " (mostly; z mixes the dofs of N's column)");
    }
  for (const sv::LinearInput& u : inputs) {
    out.input_names.push_back(u.name);
    out.input_units.push_back(sv::input_unit(model, u));
  }
  for (const sv::LinearOutput& y : outputs)
    for (int r = 0; r < sv::output_rows(y); ++r) {
      out.output_names.push_back(y.name + " " + sv::output_component(y, r));
      out.output_units.push_back(sv::output_unit(model, y, r));
    }
  return out;
}

}  // namespace

Modes modes(const std::string& file, const std::map<std::string, double>& set, const Options& options) {
  return modes_of(file_source(file), set, options);
}

Modes modes(const Document& model, const std::map<std::string, double>& set, const Options& options,
            const std::string& base_dir) {
  return modes_of(document_source(model, base_dir), set, options);
}

LinearModel linearize(const std::string& file, const std::map<std::string, double>& set, const Options& options) {
  return linearize_of(file_source(file), set, options);
}

LinearModel linearize(const Document& model, const std::map<std::string, double>& set, const Options& options,
                      const std::string& base_dir) {
  return linearize_of(document_source(model, base_dir), set, options);
}

}  // namespace rodforge
