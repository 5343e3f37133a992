// tagging/make_beams.hpp — soft parts made into beams: the centerline and sections extracted from each part's
// surface (topology::extract_part), named, oriented, welded where branches meet (tagging pass).
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "model/spec.hpp"
#include "tagging/project_items.hpp"
#include "topology/extract_beam.hpp"

namespace rf::tagging {

/// What a part is made of, as the extraction needs it (checked in full by the model reader's materials).
struct PartMaterial {
  double E = 0, nu = 0.3, density = 0;
};

/// One soft `parts` entry `sel` (context `ctx`, the parts it selected, its material and given name): a beam
/// per part (per branch of a branched part) into found.beams and found.beam_specs, the part's surface, and
/// fixed joints (found.welds) where branches meet.
void make_beams(const YAML::Node& sel, const std::string& ctx, const std::vector<const importer::Part*>& parts,
                const std::optional<PartMaterial>& material, const std::string& given_name, ProjectYaml& y,
                ProjectItems& found);

/// The model's beam for an extracted one: station by station, with each station's frame z axis and its
/// section (stiffness symmetrised, mass per length, rotary inertia); `src` is where the part was selected.
model::BeamSpec beam_spec(const std::string& name, const topology::ExtractedBeam& beam, const SourceLoc& src);

/// The same beam run the other way (so that its start is at the end the project names): stations reversed,
/// each frame turned half a turn about its z axis, stiffness and section shapes transformed with it.
void reverse_beam(topology::ExtractedBeam& beam);

}  // namespace rf::tagging
