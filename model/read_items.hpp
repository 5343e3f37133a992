// model/read_items.hpp — the readers of the model file's items, one per kind of map (model/read_*.cpp),
// called by read_model (model/read_spec.cpp). Each reads its map against its key table (model/model_keys.hpp),
// reports every problem it finds and returns what it could read.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/spec.hpp"
#include "model/yaml_reader.hpp"

namespace rf::model::detail {

/// Names of beams and rigid bodies (one namespace: points are written "name.end" or "name").
struct NameTable {
  struct Use {
    std::string item;  // "beams[0]"
    SourceLoc at;
  };
  std::map<std::string, Use> uses;
};

/// The item's path for messages, with its name when it has a readable one: "beams[0] 'arm'".
std::string item_ctx(const std::string& list, size_t index, const YAML::Node& n);
/// `name:` of a beam or rigid body: required, an identifier without '.', unique across both lists.
std::string read_name(Reader& r, MapReader& m, const std::string& item, NameTable& names);

// model/read_sections.cpp
void read_materials(Reader& r, const YAML::Node& n, const SourceLoc& at, Spec& spec);
ShapeSpec read_shape(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx);
SectionSpec read_section(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx);

// model/read_beams.cpp
/// `start:`/`end:`: coordinates, or the name of another item's point ("arm.end", "hub").
std::optional<PointOrRef> read_point(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label);
BeamSpec read_beam(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                   const std::string& ctx, NameTable& names);

// model/read_rigid_bodies.cpp
RigidBodySpec read_body(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                        const std::string& ctx, NameTable& names);

// model/read_time_profile.cpp
/// A time history: `profile:` of a load, `motion:` or `force:` of a joint. `table_file` receives the `file:` of a
/// table or spline profile as written (relative to the model file).
std::optional<solver::TimeProfile> read_time_profile(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                                     const std::string& ctx, std::string& table_file);

// model/read_joints.cpp
/// `names` holds the joint names read so far (they must be unique).
JointSpec read_joint(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                     std::vector<std::string>& names);

// model/read_loads.cpp
SupportSpec read_support(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx);
LoadSpec read_load(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx);

// model/read_analysis.cpp
void read_analysis(Reader& r, const YAML::Node& n, const SourceLoc& at, AnalysisSpec& an);
void read_outputs(Reader& r, const YAML::Node& n, const SourceLoc& at, OutputSpec& out);

// model/read_surfaces.cpp
SurfaceSpec read_surface(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx);
/// Every surface names a beam or rigid body of this file (or the ground), and each beam carries at most one
/// surface (its soft part; rigid bodies may carry several).
void check_surface_targets(Reader& r, const Spec& spec);

// model/read_controllers.cpp
/// `names` holds the controller names read so far (they must be unique).
ControllerSpec read_controller(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                               std::vector<std::string>& names);

}  // namespace rf::model::detail
