// common/utf8.cpp — UTF-8 validation and the Windows-1252 fallback for names from CAD files (see utf8.hpp).
// Hand-written: the check is twenty lines, and no Debian library the project already links offers it (ICU would be
// a large dependency for one function).
#include "common/utf8.hpp"

#include <cstdint>
#include <cstdio>

namespace rf {
namespace {

/// Length of the well-formed UTF-8 sequence at `at`, or 0 when there is none (the Unicode Standard, table 3-7).
size_t sequence_length(std::string_view s, size_t at) {
  const auto byte = [&](size_t k) { return static_cast<uint8_t>(s[k]); };
  const uint8_t b0 = byte(at);
  if (b0 < 0x80) return 1;
  const auto trail_in = [&](size_t k, uint8_t lo, uint8_t hi) { return k < s.size() && byte(k) >= lo && byte(k) <= hi; };
  if (b0 >= 0xC2 && b0 <= 0xDF) return trail_in(at + 1, 0x80, 0xBF) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const uint8_t lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;  // no overlongs, no surrogates
    return trail_in(at + 1, lo, hi) && trail_in(at + 2, 0x80, 0xBF) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const uint8_t lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;  // no overlongs, <= U+10FFFF
    return trail_in(at + 1, lo, hi) && trail_in(at + 2, 0x80, 0xBF) && trail_in(at + 3, 0x80, 0xBF) ? 4 : 0;
  }
  return 0;
}

void append_code_point(std::string& out, uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// Windows-1252's 0x80-0x9F (where it differs from Latin-1); 0 where the code page defines nothing.
constexpr uint16_t kCp1252High[32] = {0x20AC, 0,      0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021,
                                      0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0,      0x017D, 0,
                                      0,      0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014,
                                      0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0,      0x017E, 0x0178};

}  // namespace

std::optional<size_t> first_invalid_utf8(std::string_view text) {
  for (size_t at = 0; at < text.size();) {
    const size_t n = sequence_length(text, at);
    if (n == 0) return at;
    at += n;
  }
  return std::nullopt;
}

std::string utf8_problem(std::string_view text, size_t offset) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", offset < text.size() ? static_cast<uint8_t>(text[offset]) : 0u);
  return std::string("the byte ") + hex + " is not UTF-8 (text saved as Latin-1 or Windows-1252?)";
}

std::string to_valid_utf8(std::string_view text) {
  if (!first_invalid_utf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() + text.size() / 2);
  for (size_t at = 0; at < text.size();) {
    if (const size_t n = sequence_length(text, at); n > 0) {
      out.append(text.substr(at, n));
      at += n;
      continue;
    }
    const uint8_t b = static_cast<uint8_t>(text[at++]);
    const uint32_t c = b >= 0xA0 ? b : kCp1252High[b - 0x80];  // invalid bytes are all >= 0x80
    append_code_point(out, c == 0 ? 0xFFFD : c);
  }
  return out;
}

}  // namespace rf
