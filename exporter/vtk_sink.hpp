// exporter/vtk_sink.hpp — the ParaView series of a run: vtk/beams_NNNNNN.vtu (centrelines with displacements,
// rotations, rates, strains, section forces and stress estimates) listed by beams.pvd, and
// vtk/surfaces_NNNNNN.vtu (the placed skin) listed by surfaces.pvd.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "exporter/sink.hpp"

namespace rf::exporter {

/// The points and line cells of the beam series: each element's start and the end of each beam's last
/// element, in beam and element order; station i and i+1 bound the cells of one beam.
struct BeamStations {
  std::vector<int> elem;         // (stations) element whose frame is used
  std::vector<double> s;         // (stations) 0 or 1 along it
  std::vector<double> arc;       // (stations) arc length along the beam
  std::vector<int> beam;         // (stations)
  std::vector<Vec3> p0;          // (stations) reference position
  std::vector<Mat3> R0;          // (stations) reference section rotation
  std::vector<std::int32_t> conn, offsets;  // cells (VTK_LINE)
  std::vector<std::uint8_t> types;
};

class VtkSink : public Sink {
 public:
  void begin(const SinkContext& run) override;
  void on_frame(const Frame& frame) override;
  void finish(const RunSummary& run) override;

 private:
  void begin_surfaces(const Skin& skin);
  void write_beams(const Frame& frame);
  void write_surfaces(const Frame& frame);

  const SinkContext* run_ = nullptr;
  BeamStations stations_;
  std::vector<SectionGeometry> beam_geometry_;  // (beams) for the stress estimates
  std::vector<std::pair<double, std::string>> pvd_beams_, pvd_surfaces_;
  // ---- surfaces: cells and part numbers are the same in every frame
  std::vector<std::int32_t> surf_conn_, surf_offsets_, surf_part_point_, surf_part_cell_;
  std::vector<std::uint8_t> surf_types_;
  std::vector<float> surf_ref_;                        // 3 #V, all parts
  std::vector<float> surf_points_, surf_displacement_;  // per frame, kept so the buffers are not faulted in anew
  std::vector<std::string> surf_zlib_;  // surf_conn, _offsets, _types, _part_point, _part_cell in zlib_blocks form
};

}  // namespace rf::exporter
