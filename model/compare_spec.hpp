// model/compare_spec.hpp — equality of two Specs, told as the first difference.
#pragma once
#include <string>

#include "model/spec.hpp"

namespace rf::model {

/// The first difference between `a` and `b` as a readable path and the two values
/// ("beams[2].stations[5].section.stiffness(3,3): 1.5 vs 1.50000001"), or "" when they are equal.
/// Every field is compared, numbers exactly (== on doubles: -0 equals 0, and NaN equals NaN here);
/// SourceLocs and Spec::file (where each was read from) are ignored.
std::string first_difference(const Spec& a, const Spec& b);

}  // namespace rf::model
