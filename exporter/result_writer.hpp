// exporter/result_writer.hpp — everything a run writes to its output folder, fed one frame at a time
// (a converged load increment or an output time), so long runs stream to disk. The CLI creates one
// ResultWriter per run; formats are added here, not in the CLI.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "exporter/skin.hpp"
#include "exporter/write_results.hpp"
#include "solver/model.hpp"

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
};

/// What a run writes (docs/outputs.md). The defaults are what `rodforge solve` writes; the model file's
/// `outputs` section narrows or widens them.
struct WriterOptions {
  bool all_steps = true;  // store every frame (else only the reference and the last)
  bool dynamics = false;  // frames carry velocities and accelerations: nodes.csv and points.csv get their columns

  // ---- which outputs
  bool contract_tables = true;  // tables/nodes.csv and elements.csv; `rodforge export` turns it off when
                                // it writes into the results folder it reads from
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

class ResultWriter {
 public:
  /// Creates OUT and OUT/tables (throws OutputError naming the folder when it cannot).
  ResultWriter(const solver::Model& model, const std::filesystem::path& out_dir, const WriterOptions& options);
  ~ResultWriter();
  /// Stores one frame. `last` marks the final frame (always stored).
  void write_frame(const FrameData& frame, bool last = false);
  /// Closes every stream and writes summary.json; call once, converged or not.
  void finish(const RunSummary& run);
  /// The skin in use (empty when options.surfaces is false).
  const Skin& skin() const;

 private:
  const solver::Model& model_;
  std::filesystem::path out_;
  WriterOptions options_;
  std::unique_ptr<NodeTableWriter> nodes_;
  std::unique_ptr<ElementTableWriter> elements_;
  struct Extra;                  // everything added for issue 6 (result_writer.cpp)
  std::unique_ptr<Extra> extra_;
};

}  // namespace rf::exporter
