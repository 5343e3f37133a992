// study/make_designs.hpp — the design sets of a study file (docs/studies.md): grid axes and their product,
// and seeded samples of a box (Latin hypercube, uniform), reproducible on every machine.
#pragma once
#include <cstdint>
#include <vector>

namespace rf::study {

/// `count` values from `from` to `to`, both included (evenly spaced in the logarithm when `log`; from > 0).
std::vector<double> evenly_spaced(double from, double to, int count, bool log);

/// Every combination of the axes' values, the first axis varying slowest.
std::vector<std::vector<double>> grid_product(const std::vector<std::vector<double>>& axes);

/// One parameter's range in a sample: uniform in [min, max], or in the logarithm.
struct SampleBounds {
  double min = 0.0, max = 1.0;
  bool log = false;
};

/// `count` points of a Latin hypercube: each parameter's range cut into `count` equal slices (in the
/// logarithm for log bounds), each slice holding one point, at a uniform place in it.
std::vector<std::vector<double>> latin_hypercube(const std::vector<SampleBounds>& bounds, int count, uint64_t seed);
/// `count` independent uniform points.
std::vector<std::vector<double>> random_sample(const std::vector<SampleBounds>& bounds, int count, uint64_t seed);

}  // namespace rf::study
