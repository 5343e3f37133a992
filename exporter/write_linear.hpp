// exporter/write_linear.hpp — a linear state-space model (solver/state_space.hpp) as Matrix Market files with a JSON
// index naming every state, input and output with its unit.
#pragma once
#include <Eigen/SparseCore>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/state_space.hpp"

namespace rf::exporter {

/// Writes `A` as a Matrix Market file ("coordinate real general", 1-based, entries at %.17g: read back exactly by
/// SciPy's mmread, MATLAB's mmread.m, Julia's MatrixMarket.jl and Eigen's loadMarket), atomically, with `comment`
/// as its comment line. Explicit zeros are left out. Throws OutputError.
void write_matrix_market(const std::filesystem::path& path, const Eigen::SparseMatrix<double>& A,
                         const std::string& comment);

/// Writes into `dir` (created): M.mtx, Dmp.mtx (damping), K.mtx, Bu.mtx, Cz.mtx, Cv.mtx, C.mtx, D.mtx and, when the
/// first-order form was formed, A.mtx and B.mtx; and index.json (the states z_k and their rates with the node and dof
/// each mostly is, the inputs and output rows with units, the files). Returns summary.json's "linear" object as JSON
/// text (sizes, stability and the eigenvalues of A). Throws OutputError.
std::string write_linear_model(const std::filesystem::path& dir, const solver::Model& model,
                               const solver::StateSpaceModel& lm, const std::vector<solver::LinearInput>& inputs,
                               const std::vector<solver::LinearOutput>& outputs, const std::string& about);

}  // namespace rf::exporter
