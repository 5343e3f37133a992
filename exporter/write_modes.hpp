// exporter/write_modes.hpp — the tables of a modal analysis (docs/outputs.md): tables/modes.csv, one row per
// mode, and tables/mode_shapes.csv, each mode's node increments in world axes. Pure functions of (Model, the
// state the modes are about, ModalResult); files are written atomically, numbers exactly (17 digits). Also the modes'
// ParaView series and their GLB animations (modes/mode_NN.glb, the run's skin moved through a cycle of each mode).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "exporter/skin.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// Writes `path` (tables/modes.csv): header mode,kind,frequency,angular_frequency,growth_rate,eigenvalue,
/// damping_ratio,damped_frequency,damped_angular_frequency,natural_angular_frequency,overdamped,modal_mass,
/// modal_inertia,participation_x..participation_rz,effective_mass_x..effective_mass_rz; mode numbered from 1 by
/// increasing eigenvalue, kind regular/rigid/unstable; the damped columns as in solver::Mode (overdamped 0 or 1;
/// damping 0 and natural_angular_frequency = angular_frequency without joint dampers). Throws OutputError.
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

/// The amplitude a such that a * mode.shape moves no node by more than `largest` [m], nor turns one by more than
/// `largest_rotation` [rad]: the drawn size of a mode.
double mode_amplitude(const solver::Mode& mode, double largest, double largest_rotation = 0.5);

/// The node poses of `mode` displaced by a times its shape: X_WN[n] exp(hat(a shape[n])) (the solvers' right
/// increments through the SE(3) exponential, so that rotations stay rotations at any amplitude).
std::vector<SE3> displaced_poses(const std::vector<SE3>& X_WN, const solver::Mode& mode, double a);

/// Writes modes/mode_NN.glb (NN the mode's number, two digits or more) for every mode: `skin` placed at
/// displaced_poses(X_WN, mode, A sin(2 pi k / frames)), k = 0..frames, one morph-target frame each (gltf_writer), a
/// cycle played in `cycle_seconds` whatever the frequency; A = mode_amplitude(mode, 0.1 characteristic length).
/// Nothing is written for a skin without parts. Throws OutputError.
void write_mode_animations(const std::filesystem::path& out, const solver::Model& model, const std::vector<SE3>& X_WN,
                           const solver::ModalResult& result, const Skin& skin, int frames = 32,
                           double cycle_seconds = 2.0);

/// "modes/mode_07.glb" for mode 7 of `count`.
std::string mode_animation_file(int mode, int count);

}  // namespace rf::exporter
