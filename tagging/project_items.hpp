// tagging/project_items.hpp — what the tagging passes have found so far, shared between them: the imported
// geometry, the item each selected part became (beam, rigid body or ground), the beams and bodies made from
// parts, the welds between branches, the surfaces carried into the model and the choices made.
#pragma once
#include <yaml-cpp/yaml.h>

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "importer/assembly.hpp"
#include "model/spec.hpp"
#include "tagging/project_yaml.hpp"
#include "topology/extract_beam.hpp"

namespace rf::tagging {

/// A surface carried into the model: a part's mesh in world coordinates at the reference state, with the
/// beam or body it moves with.
struct ProjectSurface {
  std::string name;     // the part's name in the CAD file
  std::string item;     // beam or body name, or "ground" (a static part)
  bool on_beam = false;
  importer::TriMesh mesh_W;
  std::vector<std::string> branches;  // a branched soft part: all its beams (item is the first), else empty
};

/// What a selected part became: a beam, a rigid body or a piece of the ground.
struct PartItem {
  enum class Kind { Beam, Body, Ground } kind = Kind::Body;
  std::string name;                          // model item name ("ground" for the ground)
  std::vector<const importer::Part*> parts;
  int beam = -1;                             // index in ProjectItems::beams
  SourceLoc selected_at;
};

struct ProjectItems {
  std::string dir;                                         // the project file's folder (relative paths)
  importer::Assembly assembly;                             // every part, frame, URDF joint and inertial
  std::vector<PartItem> items;
  std::map<std::string, int> alias;                        // item, part or URDF link name -> item
  std::map<std::string, std::vector<int>> link_items;      // part or URDF link -> the items it became
  std::set<std::string> used_names;                        // item names taken by parts
  std::set<std::string> referenced_urdf;                   // URDF joints that project joints stand for
  // Made from parts, in the order the model lists them (after the project's own items of each kind).
  std::vector<std::pair<std::string, topology::ExtractedBeam>> beams;  // beam name, extraction
  std::vector<model::BeamSpec> beam_specs;                 // the same beams, as the model has them
  std::vector<model::RigidBodySpec> bodies;
  std::vector<model::JointSpec> welds;                     // fixed joints between branches of one part
  std::vector<model::JointSpec> urdf_joints;               // URDF joints no project joint stands for
  std::vector<ProjectSurface> surfaces;
  std::deque<importer::Part> body_parts;  // separate bodies of soft parts (topology::separate_bodies)
  std::map<std::string, std::vector<std::string>> separate_bodies;  // such a part's name (or URDF link) -> its
                                                                    // bodies' part names, largest first
  std::vector<std::string> choices;                        // what was decided, one line each
  // ResolveOptions::leave_out_failed_parts: a soft part that becomes no beam is left out with its problems, and
  // the entries that name it are dropped (a line in choices each).
  bool leave_out_failed_parts = false;
  std::set<std::string> left_out_names;                    // its part, URDF link and given names
  std::vector<std::string> left_out_parts;
  std::vector<Diagnostic> left_out_problems;
};

/// `path` from the project's folder (unless absolute), normalised.
std::string project_path(const ProjectItems& found, const std::string& path);

/// Adds an item and makes it findable by its name and by the names of its parts and URDF links, and by
/// `also_named` when given (the part that a separate body of a soft part was cut from).
void register_item(ProjectItems& found, PartItem item, const std::string& also_named = "");
/// `name` as the item name the project gives (reported at `at` when another item has it already).
std::string claim_name(ProjectItems& found, const std::string& name, const YAML::Node& at, ProjectYaml& y);

/// The item a name stands for. A URDF link whose parts became several items (a soft tube and the rigid
/// housings at its ends) stands for the one nearest `near` (a joint's origin), when given.
const PartItem* find_item(const ProjectItems& found, const YAML::Node& ref, const std::optional<Vec3>& near = std::nullopt);
/// "no part 'x' (did you mean 'y'?)" at `ref`; for a part left out (leave_out_failed_parts), a line in the
/// choices instead.
void report_unknown_part(ProjectItems& found, const YAML::Node& ref, const std::string& ctx, ProjectYaml& y);
/// The geometry's marker frame named by `name`, or an error with the nearest name and the list.
const importer::Frame* marker_frame(const ProjectItems& found, const YAML::Node& name, const std::string& ctx,
                                    ProjectYaml& y);

/// The first beam of each body when `name` names a soft part of separate bodies (ProjectItems::separate_bodies),
/// else empty.
std::vector<const PartItem*> separate_body_items(const ProjectItems& found, const std::string& name);
/// Reports at `ref`, and returns true, when `ref` names a soft part of separate bodies, where one is needed.
bool refuse_separate_bodies(const ProjectItems& found, const YAML::Node& ref, const std::string& ctx, ProjectYaml& y);

const topology::ExtractedBeam& beam_of(const ProjectItems& found, const PartItem& item);
/// The model point of an item for a joint at `x`: the body, the ground, or the beam's end nearest `x`
/// (a soft part needs `x`: reported at `at` without it).
std::string point_of(const ProjectItems& found, const PartItem& item, const std::optional<Vec3>& x, const YAML::Node& at,
                     const std::string& ctx, ProjectYaml& y);

/// A part's vertices and triangles in world coordinates; the surface of all parts of an item.
std::vector<Vec3> world_vertices(const importer::Part& p);
importer::TriMesh world_mesh(const importer::Part& p);
std::pair<std::vector<Vec3>, std::vector<std::array<int, 3>>> surface_of(const PartItem& item);

}  // namespace rf::tagging
