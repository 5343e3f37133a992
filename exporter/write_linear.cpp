// exporter/write_linear.cpp — Matrix Market files and the JSON index of a linear model.
#include "exporter/write_linear.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "exporter/atomic_file.hpp"

namespace rf::exporter {
namespace {

using ordered_json = nlohmann::ordered_json;

const char* const kLinearDofNames[6] = {"translation x", "translation y", "translation z",
                                        "rotation x",    "rotation y",    "rotation z"};

// An eigenvalue of A counts as on the imaginary axis (a rigid or undamped mode) within this fraction of the
// largest eigenvalue's magnitude.
constexpr double kMarginalFraction = 1e-9;

std::string dump(const ordered_json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace

void write_matrix_market(const std::filesystem::path& path, const Eigen::SparseMatrix<double>& A,
                         const std::string& comment) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  Eigen::Index nnz = 0;
  for (Eigen::Index c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) nnz += it.value() != 0.0;
  out << "%%MatrixMarket matrix coordinate real general\n% " << comment << "\n"
      << A.rows() << " " << A.cols() << " " << nnz << "\n";
  char line[96];
  for (Eigen::Index c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      if (it.value() == 0.0) continue;
      std::snprintf(line, sizeof line, "%lld %lld %.17g\n", static_cast<long long>(it.row() + 1),
                    static_cast<long long>(it.col() + 1), it.value());
      out << line;
    }
  file.commit();
}

std::string write_linear_model(const std::filesystem::path& dir, const solver::Model& m,
                               const solver::StateSpaceModel& lm, const std::vector<solver::LinearInput>& inputs,
                               const std::vector<solver::LinearOutput>& outputs, const std::string& about) {
  ensure_directory(dir);
  using SpMat = Eigen::SparseMatrix<double>;
  const int n = lm.n_dof;
  ordered_json files = ordered_json::object();
  auto write = [&](const char* name, const SpMat& X, const std::string& what) {
    write_matrix_market(dir / name, X, what);
    files[name] = what;
  };
  write("M.mtx", lm.M, "M_r = N^T M N: mass on the generalised coordinates z [kg, kg m, kg m^2]");
  write("Dmp.mtx", lm.D, "D_r = N^T D N: the joint dampers on z [N s/m, N m s/rad]");
  write("K.mtx", lm.K, "K_r = N^T K N: tangent stiffness on z [N/m, N/rad, N m/rad]");
  write("Bu.mtx", lm.Bu, "B_u = N^T F_u: M_r z'' + D_r z' + K_r z = B_u u");
  write("Cz.mtx", lm.Cz, "C_z: y = C_z z + C_v z' + D u");
  write("Cv.mtx", lm.Cv, "C_v: y = C_z z + C_v z' + D u");
  write("C.mtx", lm.C, "C = [C_z C_v]: y = C x + D u, x = [z; z']");
  write("D.mtx", lm.Dff, "D: y = C x + D u (zero: no output depends on an input directly)");
  if (lm.first_order) {
    write("A.mtx", SpMat(lm.A.sparseView()), "A = [0 I; -M_r^-1 K_r, -M_r^-1 D_r]: x' = A x + B u, x = [z; z']");
    write("B.mtx", SpMat(lm.B.sparseView()), "B = [0; M_r^-1 B_u]: x' = A x + B u");
  }
  // States: z_k is mostly the free dof with the largest entry of N's column k (all of it when the column is that dof
  // alone), and z_k's rate follows.
  ordered_json states = ordered_json::array();
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < n; ++k) {
      double largest = -1.0, total = 0.0;
      Eigen::Index free = 0;
      int entries = 0;
      for (SpMat::InnerIterator it(lm.N, k); it; ++it, ++entries) {
        total += it.value() * it.value();
        if (std::abs(it.value()) > largest) largest = std::abs(it.value()), free = it.row();
      }
      const int dof = lm.free_dof[free];
      const std::string node = m.node_name[dof / 6], what = kLinearDofNames[dof % 6];
      const bool alone = entries == 1;
      const bool rotation = dof % 6 >= 3;
      std::string name = alone ? node + " " + what : "z_" + std::to_string(k);
      std::string unit = rotation ? "rad" : "m";
      if (pass == 1) name += "_dot", unit += "/s";
      ordered_json s = {{"index", pass * n + k},
                        {"name", name},
                        {"kind", pass == 0 ? "coordinate" : "rate"},
                        {"coordinate", k},
                        {"dominant_node", node},
                        {"dominant_dof", what},
                        {"dominant_share", total > 0.0 ? largest * largest / total : 0.0},
                        {"unit", alone ? unit : unit + " (mostly; z mixes the dofs of N's column)"}};
      states.push_back(s);
    }
  ordered_json ins = ordered_json::array();
  for (size_t k = 0; k < inputs.size(); ++k) {
    const char* kind = inputs[k].kind == solver::LinearInput::Kind::JointForce ? "joint_force"
                       : inputs[k].kind == solver::LinearInput::Kind::Load     ? "load_multiplier"
                                                                               : "actuation_level";
    ins.push_back({{"index", k}, {"name", inputs[k].name}, {"kind", kind}, {"unit", solver::input_unit(m, inputs[k])}});
  }
  ordered_json outs = ordered_json::array();
  int row = 0;
  for (const solver::LinearOutput& o : outputs)
    for (int r = 0; r < solver::output_rows(o); ++r, ++row)
      outs.push_back({{"index", row},
                      {"name", o.name + " " + solver::output_component(o, r)},
                      {"output", o.name},
                      {"component", solver::output_component(o, r)},
                      {"unit", solver::output_unit(m, o, r)}});
  ordered_json index = {{"about", about},
                        {"n_free", lm.n_free},
                        {"n_dof", n},
                        {"n_states", 2 * n},
                        {"n_inputs", inputs.size()},
                        {"n_outputs", row},
                        {"first_order", lm.first_order},
                        {"note", lm.first_order_note},
                        {"increments", "node increments H <- H exp(hat(N z)), body frames [dU; dW]"},
                        {"states", states},
                        {"inputs", ins},
                        {"outputs", outs},
                        {"files", files}};
  write_file_atomically(dir / "index.json", dump(index));

  ordered_json summary = {{"about", about},          {"n_dof", n},
                          {"n_states", 2 * n},       {"n_inputs", inputs.size()},
                          {"n_outputs", row},        {"first_order", lm.first_order},
                          {"residual", lm.residual}, {"asymmetry", lm.asymmetry}};
  if (lm.first_order && n > 0) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(lm.A, false);
    std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size());
    std::sort(ev.begin(), ev.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
      return std::abs(a) != std::abs(b) ? std::abs(a) < std::abs(b) : a.imag() < b.imag();
    });
    const double scale = std::abs(ev.back());
    double max_real = -INFINITY;
    int unstable = 0, marginal = 0;
    ordered_json list = ordered_json::array();
    for (const auto& e : ev) {
      max_real = std::max(max_real, e.real());
      if (e.real() > kMarginalFraction * scale)
        ++unstable;
      else if (e.real() >= -kMarginalFraction * scale)
        ++marginal;
      list.push_back({{"real", e.real()}, {"imag", e.imag()}});
    }
    summary["stability"] = unstable ? "unstable" : marginal ? "marginal" : "asymptotically stable";
    summary["max_real_part"] = max_real;
    summary["unstable_eigenvalues"] = unstable;
    summary["marginal_eigenvalues"] = marginal;
    summary["eigenvalues"] = list;  // [1/s], by increasing magnitude
  } else {
    summary["note"] = lm.first_order_note;
  }
  return summary.dump();
}

}  // namespace rf::exporter
