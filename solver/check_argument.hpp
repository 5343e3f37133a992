// solver/check_argument.hpp — checks of the solvers' arguments (sizes, finite values, option ranges) that
// throw std::invalid_argument with a message naming the argument.
#pragma once
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/types.hpp"

namespace rf::solver {

/// "wrong argument size: expected N, got M / hint: NAME" (as Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE).
inline void check_argument_size(long long size, long long expected, const char* name) {
  if (size == expected) return;
  throw std::invalid_argument("wrong argument size: expected " + std::to_string(expected) + ", got " +
                              std::to_string(size) + " / hint: " + name);
}

/// Throws "NAME must be WHAT, got VALUE" unless ok.
inline void check_argument(bool ok, const char* name, const char* what, double value) {
  if (ok) return;
  std::ostringstream os;
  os << name << " must be " << what << ", got " << value;
  throw std::invalid_argument(os.str());
}

inline bool is_finite(const SE3& X) { return X.R.allFinite() && X.p.allFinite(); }
template <class V>
bool is_finite(const V& x) { return x.allFinite(); }

/// Throws "NAME[i] is not finite" for the first non-finite entry of a vector of poses or twists.
template <class T>
void check_finite(const std::vector<T>& values, const char* name) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!is_finite(values[i]))
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) + "] is not finite");
}

}  // namespace rf::solver
