// exporter/write_results.hpp — result tables and the run summary (the output contract of docs/outputs.md).
// Pure functions of (Model, node poses, run info); files are written atomically.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exporter/atomic_file.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/model.hpp"

namespace rf::exporter {

/// World-frame velocity and acceleration of a point fixed at r_N in a node frame X_WN moving with body
/// twist v = [v; w] and its rate vdot: p' = R (v + w x r), p'' = R (w x (v + w x r) + v' + w' x r).
struct PointMotion {
  Vec3 velocity, acceleration, angular_velocity, angular_acceleration;
};
PointMotion point_motion(const SE3& X_WN, const Vec6& v, const Vec6& vdot, const Vec3& r_N);

/// The unit quaternion of a rotation as the tables write it: w >= 0, so that tables are comparable.
Quat table_quaternion(const Mat3& R);

/// Streams tables/nodes.csv one step at a time (header step,time,node,x,y,z,qw,qx,qy,qz and, for dynamics,
/// vx,vy,vz,wx,wy,wz,ax,ay,az,alpha_x,alpha_y,alpha_z in world axes), so long runs never hold their history
/// in memory. The file appears under its name at close().
class NodeTableWriter {
 public:
  NodeTableWriter(const std::filesystem::path& path, bool with_rates = false);
  void write_step(int step, double time, const solver::Model& model, const std::vector<SE3>& X_WN,
                  const std::vector<Vec6>* v = nullptr, const std::vector<Vec6>* vdot = nullptr);
  void close();

 private:
  AtomicFile file_;
  bool with_rates_;
};

/// The largest and smallest axial strain over an element's section, eps + z kappa_y - y kappa_z at its extreme
/// fibres (Model::fibre_yz, or a round section's rim), and the stresses E times them: the material's elastic
/// stress (an active stress, such as a chamber's pressure, is not in it). nullopt where the section's shape,
/// or its modulus, is not known.
struct FibreExtremes {
  std::optional<double> strain_max, strain_min, stress_max, stress_min;
};
FibreExtremes fibre_extremes(const solver::Model& m, int element, const Vec6& strain);

/// Streams tables/elements.csv: per element and step, strains and section forces in the section frame, and the
/// extreme fibre strains and stresses (empty cells where the section's shape is not known).
class ElementTableWriter {
 public:
  explicit ElementTableWriter(const std::filesystem::path& path);
  void write_step(int step, double time, const solver::Model& model, const std::vector<Vec6>& strain,
                  const std::vector<Vec6>& stress);
  void close();

 private:
  AtomicFile file_;
};

struct RunSummary {
  std::string status;            // "converged", "failed" or "interrupted"
  std::string analysis;          // "static", "dynamic", "modal" or "linearize"
  std::string message;
  std::string model_file;
  int steps = 0;
  int rejected_steps = 0;
  int newton_iterations = 0;
  double load_factor = 0.0;
  double wall_seconds = 0.0;
  std::vector<std::string> output_points;  // empty: every named point
  std::vector<std::string> support_points; // for the reactions block
  std::vector<SE3> X_WN;                   // final node poses
  Eigen::VectorXd reactions;               // (6 n_nodes) node body frames
  std::vector<std::string> warnings;
  std::string model_hash;  // model_content_hash of model_file; empty: ResultWriter::finish takes
                           // file_content_hash (a model without referenced files)
  // A modal analysis: the modes found (null: none, as when the equilibrium failed) and the state they are about
  // ("reference" or "static"); summary.json's "modes".
  const solver::ModalResult* modes = nullptr;
  std::string modes_about;
  // A linearize analysis: summary.json's "linear" object as JSON text (write_linear_model's), or "".
  std::string linear;
  // A dynamic run paced to the wall clock (`--realtime`): summary.json's "realtime" object as JSON text, or "".
  std::string realtime;
};

/// Content hash of a file, "fnv1a64:" + 16 hex digits (change detection, not security); "" if unreadable.
std::string file_content_hash(const std::filesystem::path& path);

/// The hash recorded for a model (summary.json, `run --reuse`): of the model file's content and of every file
/// it refers to (model::referenced_files), in order, so that a changed profile table or mesh is a changed
/// model. With no referenced files it is file_content_hash(model_file).
std::string model_content_hash(const std::filesystem::path& model_file, const std::vector<std::string>& referenced);

/// Writes summary.json (status, analysis, message, steps, newton_iterations, wall_seconds, points, ...).
void write_summary(const std::filesystem::path& path, const solver::Model& model, const RunSummary& run);

}  // namespace rf::exporter
