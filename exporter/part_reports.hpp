// exporter/part_reports.hpp — per-part reports of an extracted beam (`rodforge build`'s parts/<beam>/ folder).
#pragma once
#include <string>

namespace rf::topology {
struct ExtractedBeam;
}

namespace rf::exporter {

/// The station table (CSV): per station its arc length, frame origin, section properties and stiffness.
std::string stations_csv(const topology::ExtractedBeam& beam);
/// A side view with sections (SVG): the silhouette, the centerline, the cut at every station and three
/// sections true to shape below.
std::string outline_svg(const topology::ExtractedBeam& beam);

}  // namespace rf::exporter
