// exporter/write_modes.hpp — the tables of a modal analysis (docs/outputs.md): tables/modes.csv, one row per
// mode, and tables/mode_shapes.csv, each mode's node increments in world axes. Pure functions of (Model, the
// state the modes are about, ModalResult); files are written atomically, numbers exactly (17 digits).
#pragma once
#include <filesystem>
#include <vector>

#include "solver/modal_analysis.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// Writes `path` (tables/modes.csv): header mode,kind,frequency,angular_frequency,growth_rate,eigenvalue,
/// modal_mass,modal_inertia,participation_x..participation_rz,effective_mass_x..effective_mass_rz; mode numbered
/// from 1 by increasing eigenvalue, kind regular/rigid/unstable. Throws OutputError.
void write_modes_table(const std::filesystem::path& path, const solver::ModalResult& result);

/// Writes `path` (tables/mode_shapes.csv): header mode,node,ux,uy,uz,rx,ry,rz, one row per mode and node: the
/// mass-normalised shape's translation R dU and rotation R dW in world axes, R the node's rotation in `X_WN` (the
/// state the modes are about). Throws OutputError.
void write_mode_shapes_table(const std::filesystem::path& path, const solver::Model& model,
                             const std::vector<SE3>& X_WN, const solver::ModalResult& result);

/// The node translations [m] and rotation vectors [rad] of `mode` in world axes, scaled so that the largest
/// translation is `largest` (unscaled when the mode has no translation): the displacement field of a mode shape
/// drawn on the model.
std::vector<Vec6> world_mode_shape(const std::vector<SE3>& X_WN, const solver::Mode& mode, double largest);

/// Writes the ParaView series of the modes into `out`: modes.pvd listing vtk/modes_NNNNNN.vtu, one per mode
/// (its TimeValue the mode's number): the nodes at the state (points) joined by the elements (lines), with point
/// data `displacement` [m] (the shape scaled so that its largest translation is 10 % of the model size,
/// Model::characteristic_length) and `rotation` [rad] (scaled alike), world axes. Throws OutputError.
void write_mode_series(const std::filesystem::path& out, const solver::Model& model, const std::vector<SE3>& X_WN,
                       const solver::ModalResult& result);

}  // namespace rf::exporter
