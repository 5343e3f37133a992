// tagging/beam_yaml.hpp — a soft part's extracted beam (topology::ExtractedBeam) as the tagging stage hands it
// to the model file: station by station, and oriented the way the project asks.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

#include "topology/extract_beam.hpp"

namespace rf::tagging {

/// The model file's beam `{name, stations: [{position, z_axis, section: {stiffness 6x6, mass_per_length,
/// rotary_inertia}}]}`, numbers written to read back exactly, the stiffness symmetrised.
YAML::Node beam_node(const std::string& name, const topology::ExtractedBeam& beam);

/// The same beam run the other way (so that its start is at the end the project names): stations reversed,
/// each frame turned half a turn about its z axis, stiffness and section shapes transformed with it.
void reverse_beam(topology::ExtractedBeam& beam);

}  // namespace rf::tagging
