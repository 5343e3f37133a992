// tests/tagging/make_beams_test.cpp — an extracted beam as the model's station-by-station beam: positions,
// section axes, the symmetric part of the stiffness and the mass terms, exactly.
#include <gtest/gtest.h>

#include "tagging/make_beams.hpp"
#include "tests/tagging/pass_fixtures.hpp"

namespace {

TEST(BeamSpec, StationsCarryTheExtractedFramesAndSections) {
  const rf::topology::ExtractedBeam b = rf::test::straight_beam(3, 0.5);
  const rf::SourceLoc at{"p.yaml", 7, 5};
  const rf::model::BeamSpec spec = rf::tagging::beam_spec("arm", b, at);
  EXPECT_EQ(spec.name, "arm");
  EXPECT_EQ(spec.src.line, 7);
  ASSERT_EQ(spec.stations.size(), 3u);
  EXPECT_EQ(spec.elements, 2);
  for (size_t k = 0; k < 3; ++k) {
    const auto& st = spec.stations[k];
    EXPECT_EQ(st.position, b.stations[k].X_WS.p);
    EXPECT_EQ(*st.z_axis, rf::Vec3(b.stations[k].X_WS.R.col(2)));
    const rf::Mat6& C = *st.section.stiffness;
    EXPECT_EQ(C, C.transpose());
    EXPECT_EQ(C(0, 5), 0.25);  // the mean of C(0, 5) = 0.5 and C(5, 0) = 0
    EXPECT_EQ(C(1, 1), 1.0);
    EXPECT_EQ(*st.section.mass_per_length, 1.5);
    EXPECT_EQ(*st.section.rotary_inertia, rf::Vec3(0.25, 0.125, 0.125));
  }
}

TEST(BeamSpec, AReversedBeamStartsWhereItEnded) {
  rf::topology::ExtractedBeam b = rf::test::straight_beam(4, 0.5);
  rf::tagging::reverse_beam(b);
  const rf::model::BeamSpec spec = rf::tagging::beam_spec("arm", b, {});
  EXPECT_EQ(spec.stations.front().position, rf::Vec3(0.5, 0, 0));
  EXPECT_EQ(spec.stations.back().position, rf::Vec3(0, 0, 0));
  EXPECT_EQ(b.stations.front().s, 0.0);
  EXPECT_EQ(*spec.stations[0].z_axis, rf::Vec3(0, 0, 1));  // turned about z: z stays
  EXPECT_EQ((*spec.stations[0].section.stiffness)(0, 5), -0.25);  // the axial-bending coupling turns with y
}

// The fibres of a CAD beam: the corners of each station's convex outline (a notch and a hole do not make a
// fibre), and the modulus its stiffness was made of.
TEST(BeamSpec, StationsCarryTheCornersOfTheirOutlineAndTheModulus) {
  rf::topology::ExtractedBeam b = rf::test::straight_beam(2, 0.5);
  for (auto& st : b.stations) {
    rf::topology::SectionRegion l;  // an L, 0.02 x 0.01 with a 0.01 x 0.005 notch, and a small hole
    l.outer = {{-0.01, -0.005}, {0.01, -0.005}, {0.01, 0.0}, {0.0, 0.0}, {0.0, 0.005}, {-0.01, 0.005}};
    l.holes = {{{-0.008, -0.003}, {-0.008, -0.002}, {-0.007, -0.002}}};
    st.shape.regions = {l};
    st.properties.area = 1.5e-4;
    st.stiffness.C(0, 0) = 150.0;  // EA [N]
  }
  const rf::model::BeamSpec spec = rf::tagging::beam_spec("arm", b, {});
  const std::vector<rf::Vec2> hull = {{-0.01, -0.005}, {0.01, -0.005}, {0.01, 0.0}, {0.0, 0.005}, {-0.01, 0.005}};
  for (const auto& st : spec.stations) {
    EXPECT_EQ(st.section.fibres, hull);
    EXPECT_EQ(*st.section.modulus, 150.0 / 1.5e-4);
  }
}

}  // namespace
