// tests/tagging/pass_fixtures.hpp — what the tagging passes find, made by hand: a ground block, a straight soft
// rod along x as an extracted beam, and a marker frame, with no project file and no extraction.
#pragma once
#include <string>

#include "importer/primitive_meshes.hpp"
#include "tagging/project_items.hpp"

namespace rf::test {

/// A straight beam from (0, 0, 0) to (length, 0, 0) with `n` stations, section frames x along the rod.
inline topology::ExtractedBeam straight_beam(int n, double length) {
  topology::ExtractedBeam b;
  b.length = length;
  for (int k = 0; k < n; ++k) {
    topology::BeamStation st;
    st.s = length * k / (n - 1);
    st.X_WS.p = Vec3(st.s, 0, 0);
    st.stiffness.C = Mat6::Identity();
    st.stiffness.C(0, 5) = 0.5;  // unsymmetric on purpose: the model gets the symmetric part
    st.stiffness.M << 1.5, 1.5, 1.5, 0.25, 0.125, 0.125;
    b.stations.push_back(st);
  }
  return b;
}

/// found: part "block" as the ground (a 0.1 m box about the origin), beam "rod" of 11 stations over 1 m along x
/// (part "rod_part"), and marker "hinge" at (1, 0, 0) with its z axis along world y.
inline void rod_on_ground(tagging::ProjectItems& found) {
  importer::Part block;
  block.name = "block";
  block.mesh = importer::make_box(Vec3(0.1, 0.1, 0.1));
  found.assembly.parts.push_back(block);
  importer::Frame hinge;
  hinge.name = "hinge";
  hinge.X_WF.p = Vec3(1, 0, 0);
  hinge.X_WF.R << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x axis world x, z axis world y
  found.assembly.frames.push_back(hinge);
  tagging::PartItem ground;
  ground.kind = tagging::PartItem::Kind::Ground;
  ground.name = "ground";
  ground.parts = {&found.assembly.parts[0]};
  tagging::register_item(found, ground);
  tagging::PartItem rod;
  rod.kind = tagging::PartItem::Kind::Beam;
  rod.name = "rod";
  rod.beam = 0;
  found.beams.emplace_back("rod", straight_beam(11, 1.0));
  tagging::register_item(found, rod);
}

}  // namespace rf::test
