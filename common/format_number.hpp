// common/format_number.hpp — the project's one number formatter: the shortest text that reads back to
// the same double, or a given number of significant digits for people to read.
#pragma once
#include <string>

namespace rf {

/// The shortest decimal text that std::from_chars (and the model reader, and any correct strtod) reads
/// back to exactly `x`: 0.1 -> "0.1", 1e6 -> "1e+06", 2.0 -> "2", -0.0 -> "-0".
/// Non-finite values are written as YAML spells them: ".inf", "-.inf", ".nan". The model reader rejects
/// them with their place, so a non-finite value that reaches a model file is reported, not read as a
/// number or a name.
std::string format_number(double x);

/// `x` to `digits` significant digits, as printf's %g writes it (for messages and reports: 0.1234567 to 4
/// digits is "0.1235", 1234567 is "1.235e+06").
std::string format_significant(double x, int digits);

}  // namespace rf
