// exporter/report.hpp — SVG plots and the offline HTML report of a run (no scripts, no network: the
// plots are inline SVG, so the page opens from disk in any browser).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "common/types.hpp"

namespace rf::exporter {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
};

/// A line plot with axes, ticks, labels (with units) and a legend, as a standalone SVG document. The y axis
/// spans at least [-y_half_range, y_half_range] (values that are zero next to a known scale stay flat
/// instead of being stretched to fill the plot).
std::string svg_line_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<PlotSeries>& series, int width = 640, int height = 400,
                          double y_half_range = 0.0);

/// A triangle soup (world coordinates) and polylines drawn as a still: orthographic view along the
/// axis in which the geometry is thinnest, triangles shaded and depth sorted, the polylines on top
/// (e.g. the reference centrelines, dashed).
struct StillScene {
  std::vector<Eigen::Vector3f> tri_vertices;  // 3 per triangle
  std::vector<std::vector<Vec3>> deformed_lines, reference_lines;
};
std::string svg_still(const StillScene& scene, const std::string& title, int width = 720, int height = 480);

/// Escapes text for HTML/SVG.
std::string html_escape(const std::string& s);

}  // namespace rf::exporter
