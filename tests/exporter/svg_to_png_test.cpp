// tests/exporter/svg_to_png_test.cpp — the PNG copy of a plot, decoded by libpng: PNG signature, the SVG's
// size, and a drawing in it (not a blank page); an unreadable SVG is an error, not an empty image.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "exporter/report.hpp"
#include "exporter/svg_to_png.hpp"

namespace rf::exporter {
namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, 3 bytes per pixel
};

Image decode(const std::string& png) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, png.data(), png.size())) throw std::runtime_error(img.message);
  img.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) throw std::runtime_error(img.message);
  return out;
}

std::string sine_plot() {
  PlotSeries s{"sin", {}, {}};
  for (int i = 0; i <= 50; ++i) {
    s.x.push_back(0.1 * i);
    s.y.push_back(std::sin(0.1 * i));
  }
  return svg_line_plot("a sine", "x [m]", "y [N]", {s});
}

TEST(SvgToPng, PlotBecomesAPngOfItsSizeWithTheDrawingInIt) {
  const std::string png = svg_to_png(sine_plot());
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image img = decode(png);
  EXPECT_EQ(img.width, 640);  // svg_line_plot's default size
  EXPECT_EQ(img.height, 400);
  // Mostly white page, with dark axes and text and a blue curve: several colours, a share of non-white pixels.
  size_t non_white = 0, dark = 0, blue = 0;
  std::set<unsigned> colours;
  for (size_t p = 0; p < img.rgb.size(); p += 3) {
    const unsigned r = img.rgb[p], g = img.rgb[p + 1], b = img.rgb[p + 2];
    colours.insert(r << 16 | g << 8 | b);
    non_white += (r < 250 || g < 250 || b < 250);
    dark += (std::max({r, g, b}) < 160);
    blue += (b > r + 80 && b > g + 20);
  }
  const double n = static_cast<double>(img.width) * img.height;
  EXPECT_GT(non_white / n, 0.01);
  EXPECT_LT(non_white / n, 0.5);
  EXPECT_GT(dark, 1000u);  // the axis box alone is ~1500 pixels long
  EXPECT_GT(blue, 400u);   // the curve is ~700 pixels long
  EXPECT_GT(colours.size(), 10u);
  EXPECT_EQ(img.rgb[0], 255);  // the corner is background: opaque white
}

TEST(SvgToPng, ScaleMultipliesTheSize) {
  const Image img = decode(svg_to_png(sine_plot(), 2.0));
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 800);
}

TEST(SvgToPng, UnreadableSvgIsAnError) {
  EXPECT_THROW(svg_to_png("<svg width='10' height='10'><rect"), std::runtime_error);
  EXPECT_THROW(svg_to_png("not svg at all"), std::runtime_error);
}

}  // namespace
}  // namespace rf::exporter
