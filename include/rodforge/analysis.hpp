// include/rodforge/analysis.hpp — library API: a modal or linearize analysis file solved in memory, its modes or its
// linear state-space model returned as dense arrays (the numbers `rodforge solve` writes to tables/modes.csv,
// tables/mode_shapes.csv and linear/*.mtx; docs/library.md).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "rodforge/document.hpp"
#include "rodforge/simulation.hpp"

namespace rodforge {

/// A dense matrix, row-major: entry (i, j) is data[i * cols + j].
struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> data;
  double operator()(int i, int j) const { return data[static_cast<size_t>(i) * cols + j]; }
};

/// The modes of `analysis: {type: modal}` (tables/modes.csv and mode_shapes.csv), by increasing eigenvalue.
struct Modes {
  std::string about;                       // "reference" or "static"
  std::vector<std::string> kinds;          // per mode: "regular", "rigid" or "unstable"
  std::vector<double> frequencies;         // [Hz] undamped
  std::vector<double> damping_ratios;      // with joint dampers, else 0
  std::vector<double> damped_frequencies;  // [Hz] with joint dampers, else 0
  std::vector<std::string> node_names;     // the compiled model's nodes
  // (n_modes x n_nodes x 6) [ux, uy, uz, rx, ry, rz] in world (mass-normalised), as mode_shapes.csv: entry (m, n, k)
  // is shapes[(m * n_nodes + n) * 6 + k].
  std::vector<double> shapes;
};

/// The linear model of `analysis: {type: linearize}` (linear/*.mtx and index.json): M z'' + Dmp z' + K z = Bu u,
/// y = Cz z + Cv z' + D u, and x' = A x + B u, y = C x + D u with x = [z; z'] (A and B empty when the model is too
/// large for the first-order form; first_order_note says why).
struct LinearModel {
  std::string about;  // "reference" or "static"
  Matrix M, Dmp, K, Bu, Cz, Cv, A, B, C, D;
  bool first_order = false;
  std::string first_order_note;
  // As index.json: the states x (z_k, then their rates), the inputs u and the output rows y, with their units.
  std::vector<std::string> state_names, state_units, input_names, input_units, output_names, output_units;
};

/// Solves the modes of a modal analysis file built as `rodforge run FILE --set ...` builds it: about the reference
/// state, or the static equilibrium under its loads (about: static). Throws Error with the CLI's messages for a bad
/// file, a file of another analysis, or a failed equilibrium or eigen solve.
Modes modes(const std::string& file, const std::map<std::string, double>& set = {}, const Options& options = {});

/// The linear model of a linearize analysis file, as modes() solves its state.
LinearModel linearize(const std::string& file, const std::map<std::string, double>& set = {},
                      const Options& options = {});

/// The same for a model (or project) built in code, read and checked as a file of that content (messages name key
/// paths, as Simulation(const Document&, ...) does); relative file references start from base_dir ("": the current
/// folder).
Modes modes(const Document& model, const std::map<std::string, double>& set = {}, const Options& options = {},
            const std::string& base_dir = "");
LinearModel linearize(const Document& model, const std::map<std::string, double>& set = {}, const Options& options = {},
                      const std::string& base_dir = "");

}  // namespace rodforge
