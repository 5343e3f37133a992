// exporter/svg_to_png.hpp — PNG copies of the SVG plots, for viewers that show no SVG (the only file that
// includes librsvg and cairo).
#pragma once
#include <string>

namespace rf::exporter {

/// Renders an SVG document to PNG file bytes with librsvg, at its own size (width and height attributes) times
/// `scale`, on an opaque white background. Throws std::runtime_error (with librsvg's message) when the SVG
/// cannot be read or has no size.
std::string svg_to_png(const std::string& svg, double scale = 1.0);

}  // namespace rf::exporter
