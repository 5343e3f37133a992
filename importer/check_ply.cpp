// importer/check_ply.cpp — structural check of a PLY file before assimp reads it, so bad files give a message.
// Hand-written rather than delegated: the point is to walk the file exactly as assimp 5.2.5's PLY reader
// does (its line splitting, its "comment" quirk) and stop at what that reader would loop on, which no
// PLY library can tell us. Nothing is converted here; assimp still does the reading.
#include "importer/check_ply.hpp"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

namespace rf::importer {
namespace {

bool is_line_end(char c) { return c == '\n' || c == '\r' || c == '\0' || c == '\f'; }  // as assimp's IsLineEnd
bool is_blank(char c) { return c == ' ' || c == '\t'; }

// The lines of a file as assimp's IOStreamBuffer::getNextLine hands them out: a line end at the read position
// makes it skip to just after the next '\n' (so "\r\n" is one break, and one empty line after a line is
// swallowed), then the line runs to the next line end and the position moves one character past it.
class AssimpLines {
 public:
  AssimpLines(const char* data, size_t size) : data_(data), size_(size) {}
  /// The next line, or nothing at the end of the data; `line_number()` is then its 1-based '\n' count.
  std::optional<std::string_view> next() {
    if (pos_ < size_ && is_line_end(data_[pos_])) {
      while (pos_ < size_ && data_[pos_] != '\n') ++pos_;
      ++pos_;
    }
    if (pos_ >= size_) return std::nullopt;
    line_ = newlines_before(pos_) + 1;
    const size_t begin = pos_;
    while (pos_ < size_ && !is_line_end(data_[pos_])) ++pos_;
    const std::string_view line(data_ + begin, pos_ - begin);
    ++pos_;
    return line;
  }
  int line_number() const { return line_; }
  /// Where assimp's binary reader starts: just past the character that ended the last line.
  size_t position() const { return pos_ < size_ ? pos_ : size_; }

 private:
  int newlines_before(size_t p) {  // counted incrementally: lines are handed out in order
    for (; counted_to_ < p; ++counted_to_) newlines_ += data_[counted_to_] == '\n';
    return newlines_;
  }
  const char* data_;
  size_t size_;
  size_t pos_ = 0;
  size_t counted_to_ = 0;
  int newlines_ = 0;
  int line_ = 0;
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const size_t b = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > b) words.push_back(line.substr(b, i - b));
  }
  return words;
}

// assimp's strtoul10: the leading decimal digits, wrapping like its unsigned int.
uint32_t leading_digits(std::string_view s) {
  uint32_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') break;
    v = v * 10u + static_cast<uint32_t>(c - '0');
  }
  return v;
}

std::optional<uint64_t> whole_number(std::string_view s) {
  if (s.empty() || s.size() > 19) return std::nullopt;
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10u + static_cast<uint64_t>(c - '0');
  }
  return v;
}

// A word of the file as it goes into a message: bytes that are not printable ASCII as \xNN.
std::string in_quotes(std::string_view w) {
  static const char* const hex = "0123456789abcdef";
  std::string out = "'";
  for (char c : w.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) out += c;
    else out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
  }
  return out + (w.size() > 40 ? "...'" : "'");
}

struct ScalarType {
  int bytes = 0;
  bool is_signed = false;
};

std::optional<ScalarType> parse_type(std::string_view t) {
  if (t == "char" || t == "int8") return ScalarType{1, true};
  if (t == "uchar" || t == "uint8") return ScalarType{1, false};
  if (t == "short" || t == "int16") return ScalarType{2, true};
  if (t == "ushort" || t == "uint16") return ScalarType{2, false};
  if (t == "int" || t == "int32") return ScalarType{4, true};
  if (t == "uint" || t == "uint32") return ScalarType{4, false};
  if (t == "float" || t == "float32") return ScalarType{4, true};
  if (t == "double" || t == "float64") return ScalarType{8, true};
  return std::nullopt;
}
constexpr const char* kTypeNames = "char, uchar, short, ushort, int, uint, float, double or their int8..float64 names";

struct Property {
  bool is_list = false;
  ScalarType count_type;  // lists only
  ScalarType value_type;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  int line = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
};

// Element names assimp's ParseSemantic knows. For any other name assimp 5.2.5 takes the count from the name's
// leading digits (usually 0), so that element's lines or bytes would be read as the next element's.
bool is_semantic(std::string_view w) { return w == "vertex" || w == "face" || w == "tristrips" || w == "edge" || w == "material"; }

std::optional<Header> parse_header(AssimpLines& lines, const std::string& file, DiagnosticSink& sink) {
  auto fail = [&](int line, const std::string& what) {
    sink.error({file, line}, "PLY header: " + what);
    return std::nullopt;
  };
  lines.next();  // "ply", checked by looks_like_ply
  Header h;
  {
    const auto format_line = lines.next();
    const auto w = format_line ? split_words(*format_line) : std::vector<std::string_view>{};
    if (w.size() < 2 || w[0] != "format")
      return fail(lines.line_number(), "the second line must be 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    if (w[1] == "ascii") h.format = Format::Ascii;
    else if (w[1] == "binary_little_endian") h.format = Format::BinaryLittle;
    else if (w[1] == "binary_big_endian") h.format = Format::BinaryBig;
    else
      return fail(lines.line_number(), "unknown format " + in_quotes(w[1]));
  }
  // In assimp 5.2.5 an element's property list ends at the first line that is not a property (a comment too:
  // its comment skipping works on a copy); properties after that are silently dropped.
  bool in_element = false;
  while (const auto line = lines.next()) {
    const int n = lines.line_number();
    const auto w = split_words(*line);
    const bool is_property = !w.empty() && w[0] == "property";
    if (!is_property) in_element = false;
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") return h;
    if (w[0] == "element") {
      if (w.size() == 3 && w[1] == "TextureFile") continue;  // a material reference assimp reads no instances for
      if (w.size() != 3) return fail(n, "'element' needs a name and a count (\"element vertex 8\")");
      const auto count = whole_number(w[2]);
      if (!count || *count > 0xffffffffu)
        return fail(n,
                    "element " + in_quotes(w[1]) + " count " + in_quotes(w[2]) + " is not a whole number below 2^32");
      if (!is_semantic(w[1]) && leading_digits(w[1]) != *count)
        return fail(n, "element " + in_quotes(w[1]) + " is not one assimp reads (vertex, face, tristrips, edge, " +
                           "material); its " + std::string(w[2]) + " instances would be read as the next element's");
      h.elements.push_back({std::string(w[1]), *count, n, {}});
      in_element = true;
      continue;
    }
    if (w[0] == "property") {
      if (!in_element || h.elements.empty())
        return fail(n, "'property' not right after its element's line or properties (assimp drops properties " +
                           std::string("after a comment, obj_info or blank line)"));
      Property p;
      const bool list = w.size() >= 2 && w[1] == "list";
      if (w.size() != (list ? 5u : 3u))
        return fail(n, list ? "'property list' needs a count type, a value type and a name"
                            : "'property' needs a type and a name (\"property float x\")");
      const auto value_type = parse_type(w[list ? 3 : 1]);
      const auto count_type = list ? parse_type(w[2]) : ScalarType{};
      if (!value_type || !count_type)
        return fail(
            n, "property type " + in_quotes(!count_type ? w[2] : w[list ? 3 : 1]) + " is not one of " + kTypeNames);
      p.is_list = list;
      p.value_type = *value_type;
      p.count_type = *count_type;
      h.elements.back().properties.push_back(p);
      continue;
    }
    return fail(n, "unknown keyword " + in_quotes(w[0]) + " (a PLY header has only comment, obj_info, element, " +
                       "property and end_header lines)");
  }
  return fail(lines.line_number(), "no 'end_header' line (truncated or corrupted file); assimp would read forever");
}

std::string instance_name(const Element& e, uint64_t i) {
  return "element " + in_quotes(e.name) + " (header line " + std::to_string(e.line) + ") instance " +
         std::to_string(i + 1) + " of " + std::to_string(e.count);
}

bool walk_ascii(AssimpLines& lines, const Header& h, const std::string& file, DiagnosticSink& sink) {
  for (const Element& e : h.elements) {
    for (uint64_t i = 0; i < e.count; ++i) {
      const auto line = lines.next();
      if (!line) {
        sink.error({file}, "PLY body ends before " + instance_name(e, i) + " (truncated file, or a count too large)");
        return false;
      }
      if (e.properties.empty()) continue;  // assimp skips the line
      const auto w = split_words(*line);
      size_t at = 0;
      for (const Property& p : e.properties) {
        uint64_t needed = 1;
        if (p.is_list) {
          const auto n = at < w.size() ? whole_number(w[at]) : std::nullopt;
          if (!n) {
            sink.error({file, lines.line_number()}, "PLY " + instance_name(e, i) + ": list length " +
                                                        in_quotes(at < w.size() ? w[at] : "") +
                                                        " is not a whole number");
            return false;
          }
          needed = 1 + *n;
        }
        if (w.size() - at < needed) {
          sink.error({file, lines.line_number()}, "PLY " + instance_name(e, i) + " has " + std::to_string(w.size()) +
                                                      " values, fewer than its properties need");
          return false;
        }
        at += static_cast<size_t>(needed);
      }
    }
  }
  return true;
}

uint64_t read_count(const unsigned char* p, ScalarType t, bool big_endian, bool& negative) {
  uint64_t v = 0;
  for (int k = 0; k < t.bytes; ++k) v |= uint64_t(p[big_endian ? t.bytes - 1 - k : k]) << (8 * k);
  negative = t.is_signed && (v >> (8 * t.bytes - 1)) != 0;
  return v;
}

bool walk_binary(const char* data, size_t size, size_t body, const Header& h, const std::string& file,
                 DiagnosticSink& sink) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  const bool big = h.format == Format::BinaryBig;
  size_t at = body;
  for (const Element& e : h.elements) {
    // An element of no bytes costs assimp a loop turn per instance; more turns than bytes in the file is a hang.
    if (e.properties.empty() && e.count > size) {
      sink.error({file, e.line}, "PLY element " + in_quotes(e.name) + " has no properties but " +
                                     std::to_string(e.count) + " instances");
      return false;
    }
    for (uint64_t i = 0; i < e.count && !e.properties.empty(); ++i) {
      for (const Property& p : e.properties) {
        uint64_t need = static_cast<uint64_t>(p.is_list ? p.count_type.bytes : p.value_type.bytes);
        if (p.is_list && size - at >= need) {
          bool negative = false;
          const uint64_t n = read_count(bytes + at, p.count_type, big, negative);
          if (negative) {
            sink.error({file}, "PLY " + instance_name(e, i) + ": negative list length");
            return false;
          }
          at += static_cast<size_t>(need);
          need = n * static_cast<uint64_t>(p.value_type.bytes);
        }
        if (size - at < need) {
          sink.error({file}, "PLY binary body ends inside " + instance_name(e, i) + " (" + std::to_string(size - body) +
                                 " bytes after the header; truncated file, or a count or list length too large)");
          return false;
        }
        at += static_cast<size_t>(need);
      }
    }
  }
  return true;
}

}  // namespace

bool looks_like_ply(const char* data, size_t size) {
  size_t i = 0;
  if (size > 0 && is_line_end(data[0])) {  // assimp skips a leading line break before its magic check
    while (i < size && data[i] != '\n') ++i;
    ++i;
  }
  if (size < i + 3) return false;
  auto is = [&](size_t k, char c) { return data[i + k] == c || data[i + k] == c - 'a' + 'A'; };
  return is(0, 'p') && is(1, 'l') && is(2, 'y');
}

bool check_ply(const char* data, size_t size, const std::string& file, DiagnosticSink& sink) {
  AssimpLines lines(data, size);
  const auto header = parse_header(lines, file, sink);
  if (!header) return false;
  if (header->format == Format::Ascii) return walk_ascii(lines, *header, file, sink);
  return walk_binary(data, size, lines.position(), *header, file, sink);
}

}  // namespace rf::importer
