// exporter/sink.hpp — one output family of a run (tables, ParaView series, animation, meshes, plots, report):
// the frame it is fed, what every sink of the run shares, and the Sink interface ResultWriter drives.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "exporter/skin.hpp"
#include "exporter/write_energy.hpp"
#include "exporter/write_results.hpp"
#include "solver/model.hpp"
#include "solver/state.hpp"

namespace rf::exporter {

/// One stored state of a run.
struct FrameData {
  int step = 0;                                 // 0 = reference state
  double time = 0.0;                            // statics: load factor; dynamics: time [s]
  const std::vector<SE3>* X_WN = nullptr;       // node poses (n_nodes)
  const std::vector<Vec6>* velocity = nullptr;  // body-frame node twists (n_nodes), dynamics only
  const std::vector<Vec6>* acceleration = nullptr;
  const std::vector<Vec6>* elem_strain = nullptr;  // (n_elements) strain minus reference strain
  const std::vector<Vec6>* elem_stress = nullptr;  // (n_elements) section forces and moments
  const Eigen::VectorXd* reactions = nullptr;      // (6 n_nodes) support reactions, node body frames; optional:
                                                   // without it tables/reactions.csv has the final state only
  const Eigen::VectorXd* constraint_forces = nullptr;  // joint multipliers (n_constraints): tables/joints.csv
  const std::vector<double>* joint_q = nullptr;        // joint coordinates (n_joints), continuous along the run
  const EnergyRow* energy = nullptr;                   // dynamics: the step's energies (tables/energy.csv)
  const solver::Inputs* inputs = nullptr;              // the inputs set while stepping (drives in joints.csv), or null
  const std::vector<solver::ControllerMemory>* controllers = nullptr;  // dynamics: tables/controllers.csv, or null
};

/// What a run writes (docs/outputs.md). The defaults are what `rodforge solve` writes; the model file's
/// `outputs` section narrows or widens them. output_families() turns the switches into the sinks of a run.
struct WriterOptions {
  bool all_steps = true;  // store every frame (else only the reference and the last)
  bool dynamics = false;  // frames carry velocities and accelerations: nodes.csv and points.csv get their columns

  // ---- which outputs
  bool contract_tables = true;  // tables/nodes.csv and elements.csv; `rodforge export` turns it off when
                                // it writes into the results folder it reads from
  bool step_tables = true;      // with contract_tables: tables/energy.csv (dynamics) and joints.csv (a model
                                // with joints), a row per solver step; `rodforge export` has no steps for them
  bool tables = true;      // tables/stations.csv, points.csv, reactions.csv (summary.json is always written)
  bool vtk = true;         // ParaView series: beams.pvd, surfaces.pvd and vtk/*.vtu
  bool animation = true;   // animation.glb: the whole run, morph-target animated
  bool report = true;      // plots/*.svg and report.html
  bool png_plots = false;  // with report: plots/*.png next to every SVG (same drawing, rendered by librsvg), for
                           // viewers and documents that show no SVG
  std::vector<std::string> mesh_formats;  // deformed meshes per stored frame, in meshes/FORMAT/: any of
                                          // mesh_formats() = stl, obj, ply, 3mf, gltf, glb (default none)
  bool meshes_last_frame_only = false;    // mesh_formats for the last frame only
  std::vector<std::string> points;        // named points for points.csv and the plots; empty: every beam's
                                          // start and end and every rigid body

  // ---- deformed geometry
  bool surfaces = true;                   // skin and place surfaces (vtk surfaces, animation, meshes, still)
  std::shared_ptr<const Skin> skin;       // bound CAD parts (importer/topology); null: generated beam surfaces
  std::vector<BeamSection> beam_sections; // (n_beams, may be shorter) known section shapes; missing or
                                          // Equivalent: the equivalent circle of equivalent_section()
  int surface_segments = 16;              // vertices around a generated round section
  int rings_per_element = 4;              // generated rings per element
  bool save_skin = true;                  // geometry/skin.rfskin, for `rodforge export`
  int animation_max_frames = 250;         // frames kept in animation.glb (evenly chosen, first and last kept)
  double animation_seconds = 4.0;         // statics: animation length for load factor 0 to 1 [s]
};

/// The skin of a run and its parts placed at the latest stored frame (ResultWriter places them before it
/// feeds the frame to the sinks; at finish they still hold the last stored frame).
struct PlacedSkin {
  std::shared_ptr<const Skin> skin;
  std::vector<std::vector<Eigen::Vector3f>> positions;  // (parts) placed vertices
};

/// What every sink of a run shares; owned by ResultWriter, it outlives the sinks' finish().
struct SinkContext {
  const solver::Model& model;
  std::filesystem::path out;          // the run's output folder (exists, with tables/ in it)
  const WriterOptions& options;
  const PlacedSkin* surfaces = nullptr;  // null when no sink of the run needs surfaces
};

/// One stored frame as the sinks see it: the solver's data and the element frames at its node poses.
struct Frame {
  const FrameData& data;
  const ElementFrames& element_frames;  // compute_element_frames(model, *data.X_WN)
};

/// An output family. ResultWriter calls begin() once, on_step() for every step and on_frame() for every
/// stored frame in order, then
/// finish() once (converged or not). Files are written atomically; errors throw OutputError.
class Sink {
 public:
  virtual ~Sink() = default;
  /// Headers, temporary files and folders; `run` outlives the sink's finish().
  virtual void begin(const SinkContext& run) = 0;
  /// Every step the solver reports, stored as a frame or not (for tables with a row per step); before
  /// on_frame() when the step is stored.
  virtual void on_step(const FrameData& /*step*/) {}
  virtual void on_frame(const Frame& frame) = 0;
  /// `run` has its model_hash filled in.
  virtual void finish(const RunSummary& run) = 0;
};

/// "PREFIX" + step as six digits + EXT, e.g. frame_file_name("vtk/beams_", 3, ".vtu") = "vtk/beams_000003.vtu".
std::string frame_file_name(const char* prefix, int step, const std::string& ext);

/// Indices into model.points of the points for points.csv and the plots: `names` in their order, or when
/// empty every beam's start and end and every rigid body.
std::vector<int> output_point_indices(const solver::Model& model, const std::vector<std::string>& names);

/// Whether the run is a statics run (frame times are load factors).
/// A modal or linearize run stores the state it is about: the static equilibrium's increments, or the reference state.
inline bool is_statics(const RunSummary& run) {
  return run.analysis.empty() || run.analysis == "static" || run.analysis == "modal" || run.analysis == "linearize";
}

}  // namespace rf::exporter
