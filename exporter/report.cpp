// exporter/report.cpp — small SVG plotting (no plotting library in Debian fits a C++ program without
// pulling in Python or Qt; what we need is axes, ticks, lines and a legend).
#include "exporter/report.hpp"

#include "common/format_number.hpp"

#include <charconv>
#include <cmath>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace rf::exporter {
namespace {

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string num(double v) { return format_significant(v, 6); }

// Screen coordinates with two decimals. Hand-formatted through integers: printf's "%.2f" went through
// multi-precision arithmetic and was a third of a whole small run (callgrind), for SVGs with many
// thousands of triangles.
void append_fixed2(std::string& out, double x) {
  if (!std::isfinite(x)) x = 0.0;
  long long v = std::llround(x * 100.0);
  if (v < 0) out += '-', v = -v;
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v / 100);
  out.append(b, r.ptr);
  const int frac = static_cast<int>(v % 100);
  out += '.';
  out += static_cast<char>('0' + frac / 10);
  out += static_cast<char>('0' + frac % 10);
}

std::string fmt_xy(double x, double y) {
  std::string s;
  s.reserve(24);
  append_fixed2(s, x);
  s += ',';
  append_fixed2(s, y);
  return s;
}

// "Nice" tick positions covering [lo, hi].
std::vector<double> ticks(double& lo, double& hi) {
  if (!(hi > lo)) {
    const double d = std::max(std::abs(lo) * 0.1, 1e-12);
    lo -= d;
    hi += d;
  }
  const double raw = (hi - lo) / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * mag >= raw) {
      step = f * mag;
      break;
    }
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  std::vector<double> t;
  for (double v = lo; v <= hi + 0.5 * step; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

std::string svg_line_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<PlotSeries>& series, int W, int H, double y_half_range) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (y_half_range > 0) y0 = std::min(y0, -y_half_range), y1 = std::max(y1, y_half_range);
  const std::vector<double> tx = ticks(x0, x1), ty = ticks(y0, y1);
  const double L = 80, R = 150, T = 40, B = 55;
  const double pw = W - L - R, ph = H - T - B;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * pw; };
  auto Y = [&](double v) { return T + ph - (v - y0) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << html_escape(title)
    << "</text>\n";
  for (double v : tx)
    o << "<line x1=\"" << X(v) << "\" y1=\"" << T << "\" x2=\"" << X(v) << "\" y2=\"" << T + ph
      << "\" stroke=\"#ddd\"/><text x=\"" << X(v) << "\" y=\"" << T + ph + 16 << "\" text-anchor=\"middle\">"
      << num(v) << "</text>\n";
  for (double v : ty)
    o << "<line x1=\"" << L << "\" y1=\"" << Y(v) << "\" x2=\"" << L + pw << "\" y2=\"" << Y(v)
      << "\" stroke=\"#ddd\"/><text x=\"" << L - 6 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << num(v)
      << "</text>\n";
  o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<text x=\"" << L + pw / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << html_escape(x_label)
    << "</text>\n"
    << "<text transform=\"translate(18," << T + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << html_escape(y_label) << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const char* c = kColors[k % 8];
    o << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.8\" points=\"";
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) o << fmt_xy(X(s.x[i]), Y(s.y[i])) << ' ';
    o << "\"/>\n";
    const double ly = T + 14 + 18.0 * k;
    o << "<line x1=\"" << L + pw + 10 << "\" y1=\"" << ly << "\" x2=\"" << L + pw + 34 << "\" y2=\"" << ly
      << "\" stroke=\"" << c << "\" stroke-width=\"2\"/><text x=\"" << L + pw + 40 << "\" y=\"" << ly + 4 << "\">"
      << html_escape(s.label) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string svg_still(const StillScene& sc, const std::string& title, int W, int H) {
  // View axis: the direction of least extent of the bounding box (the plane of a planar problem).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  auto grow = [&](const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (const auto& v : sc.tri_vertices) grow(v.cast<double>());
  for (const auto& l : sc.deformed_lines) for (const auto& p : l) grow(p);
  for (const auto& l : sc.reference_lines) for (const auto& p : l) grow(p);
  if (lo.x() > hi.x()) lo.setZero(), hi.setOnes();
  const Eigen::Vector3d ext = hi - lo;
  int view = 0;
  for (int k = 1; k < 3; ++k)
    if (ext[k] < ext[view]) view = k;
  // Screen axes (u right, v up) form a right-handed frame with the view axis pointing at the viewer.
  const int u = (view + 1) % 3, v = (view + 2) % 3;
  const double span = std::max({ext[u], ext[v], 1e-12});
  const double margin = 30, top = 36;
  const double scale = std::min((W - 2 * margin) / std::max(ext[u], 1e-12 * span),
                                (H - top - margin) / std::max(ext[v], 1e-12 * span));
  auto P = [&](const Eigen::Vector3d& p) {
    const double x = margin + (p[u] - lo[u]) * scale + 0.5 * ((W - 2 * margin) - ext[u] * scale);
    const double y = H - margin - (p[v] - lo[v]) * scale - 0.5 * ((H - top - margin) - ext[v] * scale);
    return fmt_xy(x, y);
  };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << html_escape(title)
    << "</text>\n";
  const char axes[] = "xyz";
  o << "<text x=\"8\" y=\"" << H - 8 << "\">view along -" << axes[view] << ": " << axes[u] << " right, " << axes[v]
    << " up</text>\n";
  for (const auto& l : sc.reference_lines) {
    o << "<polyline fill=\"none\" stroke=\"#888\" stroke-dasharray=\"5,4\" points=\"";
    for (const auto& p : l) o << P(p) << ' ';
    o << "\"/>\n";
  }
  const std::size_t nt = sc.tri_vertices.size() / 3;
  std::vector<std::size_t> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> depth(nt);
  for (std::size_t t = 0; t < nt; ++t)
    depth[t] = (sc.tri_vertices[3 * t][view] + sc.tri_vertices[3 * t + 1][view] + sc.tri_vertices[3 * t + 2][view]);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  Eigen::Vector3d light = Eigen::Vector3d::Zero();
  light[view] = 1.0;
  light[u] = -0.4;
  light[v] = 0.5;
  light.normalize();
  for (std::size_t t : order) {
    const Eigen::Vector3d a = sc.tri_vertices[3 * t].cast<double>(), b = sc.tri_vertices[3 * t + 1].cast<double>(),
                          c = sc.tri_vertices[3 * t + 2].cast<double>();
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() == 0.0) continue;
    n.normalize();
    const int shade = static_cast<int>(90 + 150 * std::abs(n.dot(light)));
    char col[16];
    std::snprintf(col, sizeof col, "#%02x%02x%02x", shade * 8 / 10, shade * 9 / 10, std::min(255, shade + 10));
    o << "<polygon points=\"" << P(a) << ' ' << P(b) << ' ' << P(c) << "\" fill=\"" << col << "\" stroke=\"" << col
      << "\" stroke-width=\"0.3\"/>\n";
  }
  for (const auto& l : sc.deformed_lines) {
    o << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" points=\"";
    for (const auto& p : l) o << P(p) << ' ';
    o << "\"/>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace rf::exporter
