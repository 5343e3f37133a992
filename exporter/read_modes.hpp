// exporter/read_modes.hpp — a modal analysis's tables read back (tables/modes.csv, tables/mode_shapes.csv, as
// write_modes.hpp writes them), so that `rodforge export` draws the modes of stored results without solving again.
#pragma once
#include <filesystem>
#include <vector>

#include "solver/modal_analysis.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// The modes of `tables`/modes.csv with their shapes from `tables`/mode_shapes.csv, the shapes turned back from
/// world axes into the node body frames of X_WN (the state the modes are about). The roots of a damped regular mode
/// are rebuilt from its damping ratio and frequencies (s = -zeta |s| +- i w_d, or an overdamped mode's two real roots
/// in ascending order, as modal_analysis gives them); a rigid or unstable mode's are not in the table and stay 0. The
/// result's counts and method (n_dof, dense, ...) are left for the caller: summary.json holds them. Throws
/// std::runtime_error naming the file and line of a missing column, a short row, a number that does not parse, an
/// unknown node or mode, or a mode without its shape.
std::vector<solver::Mode> read_modes(const std::filesystem::path& tables, const solver::Model& model,
                                     const std::vector<SE3>& X_WN);

}  // namespace rf::exporter
