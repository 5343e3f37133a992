// common/format_number.cpp — shortest round-trip text of a double (std::to_chars).
#include "common/format_number.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace rf {

std::string format_number(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buf[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string format_significant(double x, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace rf
