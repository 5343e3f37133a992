// study/make_designs.cpp — grids and seeded samples. The draws come from std::mt19937_64's raw integers,
// whose sequence the C++ standard fixes, and not from std::uniform_real_distribution, whose algorithm each
// standard library chooses: the same seed gives the same designs with any compiler.
#include "study/make_designs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <utility>

namespace rf::study {

namespace {

/// Uniform in [0, 1) with 53 random bits.
double unit_draw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// `x` to 15 significant digits: a range's values read as written (400, not 399.99999999999994: a change
/// below 1e-15 relative, far under any model's tolerance).
double as_written(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", x);
  return std::strtod(text, nullptr);
}

double place(const SampleBounds& b, double u) {
  if (b.log) return b.min * std::pow(b.max / b.min, u);
  return b.min + u * (b.max - b.min);
}

}  // namespace

std::vector<double> evenly_spaced(double from, double to, int count, bool log) {
  std::vector<double> v(static_cast<size_t>(count));
  if (count == 1) {
    v[0] = from;
    return v;
  }
  for (int i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / (count - 1);
    v[static_cast<size_t>(i)] = as_written(log ? from * std::pow(to / from, t) : from + t * (to - from));
  }
  v.front() = from;  // exactly the ends given, not their round-off
  v.back() = to;
  return v;
}

std::vector<std::vector<double>> grid_product(const std::vector<std::vector<double>>& axes) {
  std::vector<std::vector<double>> out;
  if (axes.empty()) return out;
  size_t total = 1;
  for (const auto& a : axes) total *= a.size();
  out.reserve(total);
  std::vector<size_t> index(axes.size(), 0);
  for (size_t n = 0; n < total; ++n) {
    std::vector<double> d(axes.size());
    for (size_t k = 0; k < axes.size(); ++k) d[k] = axes[k][index[k]];
    out.push_back(std::move(d));
    for (size_t k = axes.size(); k-- > 0;) {  // the last axis fastest
      if (++index[k] < axes[k].size()) break;
      index[k] = 0;
    }
  }
  return out;
}

std::vector<std::vector<double>> latin_hypercube(const std::vector<SampleBounds>& bounds, int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const size_t n = static_cast<size_t>(count);
  std::vector<std::vector<double>> out(n, std::vector<double>(bounds.size()));
  std::vector<size_t> slice(n);
  for (size_t k = 0; k < bounds.size(); ++k) {
    std::iota(slice.begin(), slice.end(), size_t{0});
    for (size_t i = n; i-- > 1;) std::swap(slice[i], slice[rng() % (i + 1)]);  // Fisher-Yates
    for (size_t i = 0; i < n; ++i)
      out[i][k] = place(bounds[k], (static_cast<double>(slice[i]) + unit_draw(rng)) / static_cast<double>(n));
  }
  return out;
}

std::vector<std::vector<double>> random_sample(const std::vector<SampleBounds>& bounds, int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out(static_cast<size_t>(count), std::vector<double>(bounds.size()));
  for (auto& d : out)
    for (size_t k = 0; k < bounds.size(); ++k) d[k] = place(bounds[k], unit_draw(rng));
  return out;
}

}  // namespace rf::study
