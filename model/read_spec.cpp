// model/read_spec.cpp — the model file (YAML) read strictly into a Spec.
// Every key is checked against the format (schemas/model.schema.json describes the same format; keep the
// two in step), every value against its type and physical range, and every problem goes to the
// DiagnosticSink with file:line:col, the item's path and name, and a suggestion for a misspelt key.
// Nothing is resolved here: cross-references between items are compile_model's job.
#include "model/spec.hpp"
#include "model/read_spec_yaml.hpp"

#include "common/format_number.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

namespace rf::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kSymmetryTol = 1e-9;  // relative, for stiffness and inertia matrices
constexpr double kTriangleTol = 1e-12; // relative slack of the inertia triangle inequality

// Shortest text that reads back as the same double (for messages).
std::string fmt(double v) { return format_number(v); }

std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i) s += (i ? sep : "") + words[i];
  return s;
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::vector<std::string> q;
  for (const auto& w : words) q.push_back("'" + w + "'");
  return join(q);
}

// ---------------------------------------------------------------------------------------------
// Scalars. yaml-cpp keeps every scalar as text; we resolve it as the YAML 1.2 core schema does (and as
// the JSON-Schema tools reading the same file do), so that `E: "2e11"` is a string, not a number.

// Quoted ('...', "...") or !!str-tagged scalars are strings whatever they contain.
bool is_explicit_string(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

enum class NumberKind { NotNumber, Finite, NonFinite, OutOfRange };

NumberKind parse_number(const std::string& text, double& value) {
  std::string_view s(text);
  bool negative = false;
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  const std::string_view body = s.substr(i);
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    value = negative ? -kInf : kInf;
    return NumberKind::NonFinite;
  }
  if (i == 0 && (body == ".nan" || body == ".NaN" || body == ".NAN")) {
    value = std::numeric_limits<double>::quiet_NaN();
    return NumberKind::NonFinite;
  }
  // Integers in base 16, 8 and 2 (0x1F, 0o17, 0b101), as YAML 1.2 and the JSON-Schema tools read them.
  if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'o' || body[1] == 'b')) {
    const int base = body[1] == 'x' ? 16 : body[1] == 'o' ? 8 : 2;
    unsigned long long u = 0;
    const char* first = body.data() + 2;
    const char* last = body.data() + body.size();
    const auto res = std::from_chars(first, last, u, base);
    if (res.ec == std::errc::result_out_of_range) return NumberKind::OutOfRange;
    if (res.ec != std::errc() || res.ptr != last) return NumberKind::NotNumber;
    value = negative ? -static_cast<double>(u) : static_cast<double>(u);
    return NumberKind::Finite;
  }
  // [0-9]* ( . [0-9]* )? ( [eE] [-+]? [0-9]+ )?, with at least one mantissa digit
  auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t j = 0, digits = 0;
  while (j < body.size() && is_digit(body[j])) ++j, ++digits;
  if (j < body.size() && body[j] == '.') {
    ++j;
    while (j < body.size() && is_digit(body[j])) ++j, ++digits;
  }
  if (digits == 0) return NumberKind::NotNumber;
  if (j < body.size() && (body[j] == 'e' || body[j] == 'E')) {
    ++j;
    if (j < body.size() && (body[j] == '+' || body[j] == '-')) ++j;
    size_t exp_digits = 0;
    while (j < body.size() && is_digit(body[j])) ++j, ++exp_digits;
    if (exp_digits == 0) return NumberKind::NotNumber;
  }
  if (j != body.size()) return NumberKind::NotNumber;
  double x = 0.0;
  const auto res = std::from_chars(body.data(), body.data() + body.size(), x);
  if (res.ec == std::errc::result_out_of_range) return NumberKind::OutOfRange;
  if (res.ec != std::errc() || res.ptr != body.data() + body.size()) return NumberKind::NotNumber;
  value = negative ? -x : x;
  return NumberKind::Finite;
}

bool is_plain_bool(const std::string& s, bool& value) {
  if (s == "true" || s == "True" || s == "TRUE") return value = true, true;
  if (s == "false" || s == "False" || s == "FALSE") return value = false, true;
  return false;
}

// "a map", "the number 3", ... for "expected X, got Y".
std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: {
      const std::string& s = n.Scalar();
      if (is_explicit_string(n)) return "the string \"" + s + "\"";
      double d;
      bool b;
      if (parse_number(s, d) != NumberKind::NotNumber) return "the number " + s;
      if (is_plain_bool(s, b)) return "the boolean " + s;
      return "the string '" + s + "'";
    }
    default: return "nothing";
  }
}

/// An accepted interval for a number: [lo, hi] with either end open or infinite.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string str() const {
    const bool has_lo = lo > -kInf, has_hi = hi < kInf;
    if (has_lo && has_hi)
      return std::string("in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
    if (has_lo) return (lo_open ? "> " : ">= ") + fmt(lo);
    if (has_hi) return (hi_open ? "< " : "<= ") + fmt(hi);
    return "any number";
  }
};
const Range kAnyNumber{};
const Range kPositive{0.0, kInf, true, false};
const Range kNonNegative{0.0, kInf, false, false};
const Range kAtLeastOne{1.0, kInf, false, false};

// ---------------------------------------------------------------------------------------------
/// Per-file state: where messages go and how YAML marks become SourceLocs.
struct Reader {
  std::string file;
  DiagnosticSink& sink;

  // yaml-cpp marks are 0-based; SourceLoc is 1-based with 0 for "unknown".
  SourceLoc loc(const YAML::Mark& m) const {
    return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
  }
  SourceLoc loc(const YAML::Node& n) const { return loc(n.Mark()); }
  void error(const SourceLoc& at, const std::string& message) { sink.error(at, message); }

  // Where to point at a value: its own mark, except for an empty value, whose mark yaml-cpp puts at the
  // next token; there `fallback` (the key, or the enclosing list) is the better place.
  SourceLoc value_loc(const YAML::Node& n, const SourceLoc& fallback) const {
    return n.IsNull() || n.Mark().line < 0 ? fallback : loc(n);
  }
};

// Typed readers for one value node. `label` is the value's path ("beams[0] 'arm': section: EA"); they
// report at `at` and return nullopt on any problem.

std::optional<double> read_number(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                                  const Range& range = kAnyNumber) {
  double v = 0.0;
  const NumberKind kind = n.IsScalar() && !is_explicit_string(n) ? parse_number(n.Scalar(), v)
                                                                 : NumberKind::NotNumber;
  switch (kind) {
    case NumberKind::NotNumber:
      r.error(at, label + ": expected a number, got " + describe(n));
      return std::nullopt;
    case NumberKind::NonFinite:
      r.error(at, label + " must be a finite number, got " + n.Scalar());
      return std::nullopt;
    case NumberKind::OutOfRange:
      r.error(at, label + ": " + n.Scalar() + " is outside the range of a double");
      return std::nullopt;
    case NumberKind::Finite: break;
  }
  if (!range.contains(v)) {
    r.error(at, label + " must be " + range.str() + ", got " + n.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<int> read_int(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                            const Range& range = kAnyNumber) {
  double v = 0.0;
  const NumberKind kind = n.IsScalar() && !is_explicit_string(n) ? parse_number(n.Scalar(), v)
                                                                 : NumberKind::NotNumber;
  if (kind == NumberKind::NonFinite) {
    r.error(at, label + " must be a finite integer, got " + n.Scalar());
    return std::nullopt;
  }
  // An integral float such as 10.0 is accepted, as JSON Schema's "integer" does.
  if (kind != NumberKind::Finite || v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max()) {
    r.error(at, label + ": expected an integer, got " + describe(n));
    return std::nullopt;
  }
  if (!range.contains(v)) {
    r.error(at, label + " must be " + range.str() + ", got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<int>(v);
}

std::optional<bool> read_bool(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label) {
  bool b = false;
  if (n.IsScalar() && !is_explicit_string(n) && is_plain_bool(n.Scalar(), b)) return b;
  r.error(at, label + ": expected true or false, got " + describe(n));
  return std::nullopt;
}

// A scalar that YAML resolves to a string (not a number or boolean).
bool is_string_scalar(const YAML::Node& n) {
  double d;
  bool b;
  return n.IsScalar() && (is_explicit_string(n) || (parse_number(n.Scalar(), d) == NumberKind::NotNumber &&
                                                    !is_plain_bool(n.Scalar(), b)));
}

std::optional<std::string> read_string(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                       const std::string& label) {
  if (n.IsScalar()) {
    if (is_string_scalar(n)) return n.Scalar();
    r.error(at, label + ": expected a string, got " + describe(n) + " (quote it if it is meant as a name)");
    return std::nullopt;
  }
  r.error(at, label + ": expected a string, got " + describe(n));
  return std::nullopt;
}

bool is_name_text(const std::string& s) {
  auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  return !s.empty() && std::none_of(s.begin(), s.end(), space);
}

// A reference by name to a point ("arm.end", "hub"), beam or material: one word. Whether it exists is
// checked later, against the whole model.
std::optional<std::string> read_ref(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                                    const std::string& what) {
  auto s = read_string(r, n, at, label);
  if (s && s->empty()) {
    r.error(at, label + ": empty name; expected " + what);
    return std::nullopt;
  }
  if (s && !is_name_text(*s)) {
    r.error(at, label + ": '" + *s + "' is not " + what + ": names contain no spaces");
    return std::nullopt;
  }
  return s;
}
const char* const kPointName = "a point name (such as 'arm.end' or 'hub')";

// A fixed-size list of numbers; each element is checked against `range` and reported at its own place.
std::optional<Eigen::VectorXd> read_numbers(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                            const std::string& label, int size, const Range& range = kAnyNumber) {
  const std::string expected = "expected a list of " + std::to_string(size) + " numbers";
  if (!n.IsSequence()) {
    r.error(at, label + ": " + expected + ", got " + describe(n));
    return std::nullopt;
  }
  if (static_cast<int>(n.size()) != size) {
    r.error(at, label + ": " + expected + ", got a list of " + std::to_string(n.size()));
    return std::nullopt;
  }
  Eigen::VectorXd v(size);
  bool ok = true;
  for (int i = 0; i < size; ++i) {
    const YAML::Node e = n[static_cast<size_t>(i)];
    const auto x = read_number(r, e, r.value_loc(e, at), label + "[" + std::to_string(i) + "]", range);
    if (x) v[i] = *x;
    ok = ok && x.has_value();
  }
  return ok ? std::optional<Eigen::VectorXd>(v) : std::nullopt;
}

std::optional<Vec3> read_vec3(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                              const Range& range = kAnyNumber) {
  const auto v = read_numbers(r, n, at, label, 3, range);
  return v ? std::optional<Vec3>(Vec3(*v)) : std::nullopt;
}

// A square matrix written as a list of rows.
std::optional<Eigen::MatrixXd> read_matrix(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                           const std::string& label, int size) {
  const std::string dims = std::to_string(size) + "x" + std::to_string(size);
  const std::string expected =
      "expected a " + dims + " matrix (a list of " + std::to_string(size) + " rows of " + std::to_string(size) +
      " numbers)";
  if (!n.IsSequence()) {
    r.error(at, label + ": " + expected + ", got " + describe(n));
    return std::nullopt;
  }
  if (static_cast<int>(n.size()) != size) {
    r.error(at, label + ": " + expected + ", got a list of " + std::to_string(n.size()));
    return std::nullopt;
  }
  Eigen::MatrixXd m(size, size);
  bool ok = true;
  for (int i = 0; i < size; ++i) {
    const YAML::Node row = n[static_cast<size_t>(i)];
    const auto v = read_numbers(r, row, r.value_loc(row, at), label + "[" + std::to_string(i) + "]", size);
    if (v) m.row(i) = v->transpose();
    ok = ok && v.has_value();
  }
  return ok ? std::optional<Eigen::MatrixXd>(m) : std::nullopt;
}

// Symmetric to kSymmetryTol relative and positive definite; otherwise says why (prefixed by `label`).
bool check_spd(Reader& r, const SourceLoc& at, const std::string& label, const Eigen::MatrixXd& m) {
  const double scale = m.cwiseAbs().maxCoeff();
  Eigen::Index i = 0, j = 0;
  const double asym = (m - m.transpose()).cwiseAbs().maxCoeff(&i, &j);
  if (asym > kSymmetryTol * scale) {
    r.error(at, label + " is not symmetric: [" + std::to_string(i) + "][" + std::to_string(j) + "] = " +
                    fmt(m(i, j)) + " but [" + std::to_string(j) + "][" + std::to_string(i) + "] = " + fmt(m(j, i)));
    return false;
  }
  const Eigen::MatrixXd sym = 0.5 * (m + m.transpose());
  if (scale == 0.0 || Eigen::LLT<Eigen::MatrixXd>(sym).info() != Eigen::Success) {
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().minCoeff();
    std::ostringstream os;  // 6 digits: the eigen solver's round-off is noise to the user
    os.precision(6);
    os << lambda_min;
    r.error(at, label + " is not positive definite (smallest eigenvalue " + os.str() + ")");
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
/// A strict view of one YAML map: reports a non-map, duplicate keys and unknown keys (with the closest
/// known one) on construction, then hands out typed values that report their own problems.
class MapReader {
 public:
  /// `ctx` is the map's path for messages ("beams[0] 'arm'", "" at top level); `known` the allowed keys,
  /// or nullopt when any key is allowed (the map of materials, keyed by name).
  MapReader(Reader& r, const YAML::Node& node, const SourceLoc& at, std::string ctx,
            std::optional<std::vector<std::string>> known)
      : r_(r), loc_(at), ctx_(std::move(ctx)) {
    if (!node.IsMap()) {
      r_.error(loc_, prefix() + "expected a map, got " + describe(node));
      return;
    }
    valid_ = true;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      const SourceLoc key_at = r_.loc(key);
      if (!key.IsScalar()) {
        r_.error(key_at, prefix() + "keys must be plain names, got " + describe(key));
        continue;
      }
      const std::string name = key.Scalar();
      if (const Entry* first = find(name)) {
        r_.error(key_at, prefix() + "duplicate key '" + name + "' (first given at line " +
                             std::to_string(first->key_loc.line) + ")");
        continue;
      }
      if (known && std::find(known->begin(), known->end(), name) == known->end()) {
        const std::string guess = closest_match(name, *known);
        r_.error(key_at, prefix() + "unknown key '" + name + "'" +
                             (guess.empty() ? " (valid keys: " + join(*known) + ")"
                                            : " (did you mean '" + guess + "'?)"));
        continue;
      }
      entries_.push_back({name, key_at, it->second});
    }
  }

  bool valid() const { return valid_; }
  const SourceLoc& loc() const { return loc_; }
  const std::string& ctx() const { return ctx_; }
  std::string prefix() const { return ctx_.empty() ? std::string() : ctx_ + ": "; }
  std::string label(const std::string& key) const { return prefix() + key; }

  bool has(const std::string& key) const { return find(key) != nullptr; }
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& e : entries_) k.push_back(e.key);
    return k;
  }
  /// The value node; only call when has(key).
  YAML::Node value(const std::string& key) const { return find(key)->value; }
  SourceLoc key_loc(const std::string& key) const { return find(key)->key_loc; }
  SourceLoc value_loc(const std::string& key) const {
    const Entry* e = find(key);
    return r_.value_loc(e->value, e->key_loc);
  }

  void missing(const std::string& key, const std::string& hint = "") const {
    r_.error(loc_, prefix() + "missing required key '" + key + "'" + hint);
  }
  /// Reports a missing required key; returns whether it is there.
  bool require(const std::string& key) const {
    if (!has(key)) missing(key);
    return has(key);
  }
  void not_allowed(const std::string& key, const std::string& why) const {
    r_.error(key_loc(key), prefix() + "'" + key + "' is not allowed " + why);
  }

  std::optional<double> number(const std::string& key, const Range& range = kAnyNumber, bool required = false) {
    if (!present(key, required)) return std::nullopt;
    return read_number(r_, value(key), value_loc(key), label(key), range);
  }
  std::optional<int> integer(const std::string& key, const Range& range = kAnyNumber, bool required = false) {
    if (!present(key, required)) return std::nullopt;
    return read_int(r_, value(key), value_loc(key), label(key), range);
  }
  std::optional<bool> boolean(const std::string& key) {
    if (!present(key, false)) return std::nullopt;
    return read_bool(r_, value(key), value_loc(key), label(key));
  }
  std::optional<std::string> string(const std::string& key, bool required = false) {
    if (!present(key, required)) return std::nullopt;
    return read_string(r_, value(key), value_loc(key), label(key));
  }
  std::optional<std::string> ref(const std::string& key, const std::string& what, bool required = false) {
    if (!present(key, required)) return std::nullopt;
    return read_ref(r_, value(key), value_loc(key), label(key), what);
  }
  std::optional<Vec3> vec3(const std::string& key, bool required = false, const Range& range = kAnyNumber) {
    if (!present(key, required)) return std::nullopt;
    return read_vec3(r_, value(key), value_loc(key), label(key), range);
  }
  /// A string that must be one of `valid`, with a suggestion when misspelt.
  std::optional<std::string> choice(const std::string& key, const std::vector<std::string>& valid,
                                    bool required = false) {
    const auto s = string(key, required);
    if (!s) return std::nullopt;
    if (std::find(valid.begin(), valid.end(), *s) != valid.end()) return s;
    const std::string guess = closest_match(*s, valid);
    r_.error(value_loc(key), prefix() + "unknown " + key + " '" + *s + "'" +
                                 (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; valid: " + join(valid));
    return std::nullopt;
  }

 private:
  struct Entry {
    std::string key;
    SourceLoc key_loc;
    YAML::Node value;  // never assigned to after construction: yaml-cpp's operator= writes through
  };
  const Entry* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  bool present(const std::string& key, bool required) const {
    if (has(key)) return true;
    if (required) missing(key);
    return false;
  }

  Reader& r_;
  SourceLoc loc_;
  std::string ctx_;
  bool valid_ = false;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------------
// Items

/// Names of beams and rigid bodies (one namespace: points are written "name.end" or "name").
struct NameTable {
  struct Use {
    std::string item;  // "beams[0]"
    SourceLoc at;
  };
  std::map<std::string, Use> uses;
};

// The item's path for messages, with its name when it has a readable one: "beams[0] 'arm'".
std::string item_ctx(const std::string& list, size_t index, const YAML::Node& n) {
  std::string ctx = list + "[" + std::to_string(index) + "]";
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == "name" && it->second.IsScalar())
        return ctx + " '" + it->second.Scalar() + "'";
  return ctx;
}

// `name:` of a beam or rigid body: required, an identifier without '.', unique across both lists.
std::string read_name(Reader& r, MapReader& m, const std::string& item, NameTable& names) {
  const auto name = m.string("name", true);
  if (!name) return {};
  const SourceLoc at = m.value_loc("name");
  const std::string& s = *name;
  auto is_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto is_rest = [&](char c) { return is_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-'; };
  if (s.find('.') != std::string::npos) {
    r.error(at, m.prefix() + "name '" + s +
                    "' must not contain '.' (it separates an item from its point, as in 'arm.end')");
  } else if (s.empty() || !is_start(s[0]) || !std::all_of(s.begin(), s.end(), is_rest)) {
    r.error(at, m.prefix() + "name '" + s +
                    "' is not a valid name (letters, digits, '_' and '-', starting with a letter or '_')");
  } else if (const auto it = names.uses.find(s); it != names.uses.end()) {
    r.error(at, m.prefix() + "duplicate name '" + s + "': already used by " + it->second.item + " (line " +
                    std::to_string(it->second.at.line) + "); beams and rigid bodies share one set of names");
  } else {
    names.uses[s] = {item, at};
  }
  return s;
}

// `start:`/`end:`: coordinates, or the name of another item's point ("arm.end", "hub").
std::optional<PointOrRef> read_point(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label) {
  PointOrRef p;
  p.src = at;
  if (n.IsSequence()) {
    p.coords = read_vec3(r, n, at, label);
    return p.coords ? std::optional<PointOrRef>(p) : std::nullopt;
  }
  if (is_string_scalar(n)) {
    const auto ref = read_ref(r, n, at, label, kPointName);
    if (!ref) return std::nullopt;
    p.ref = *ref;
    return p;
  }
  r.error(at, label + ": expected a list of 3 numbers or a point name, got " + describe(n));
  return std::nullopt;
}

std::optional<ArcSpec> read_arc(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  MapReader m(r, n, at, ctx + ": arc", std::vector<std::string>{"center", "axis", "angle", "angle_deg"});
  if (!m.valid()) return std::nullopt;
  ArcSpec arc;
  arc.src = at;
  bool ok = true;
  if (const auto c = m.vec3("center", true)) arc.center = *c; else ok = false;
  if (m.has("axis")) {
    const auto a = m.vec3("axis");
    if (a && a->norm() == 0.0) r.error(m.value_loc("axis"), m.label("axis") + " must be a nonzero vector");
    if (a && a->norm() > 0.0) arc.axis = a->normalized(); else ok = false;
  }
  // |angle| <= 2 pi: a full circle at most; the sign gives the direction about the axis.
  const auto angle = m.number("angle");
  const auto angle_deg = m.number("angle_deg");
  if (m.has("angle") && m.has("angle_deg")) {
    r.error(m.key_loc("angle_deg"), m.prefix() + "give either 'angle' [rad] or 'angle_deg', not both");
    ok = false;
  } else if (!m.has("angle") && !m.has("angle_deg")) {
    m.missing("angle", " (or 'angle_deg')");
    ok = false;
  } else if (angle) {
    if (*angle == 0.0 || std::abs(*angle) > 2.0 * kPi) {
      r.error(m.value_loc("angle"), m.label("angle") + " must be nonzero and at most 2*pi in magnitude, got " +
                                        m.value("angle").Scalar());
      ok = false;
    } else {
      arc.angle = *angle;
    }
  } else if (angle_deg) {
    if (*angle_deg == 0.0 || std::abs(*angle_deg) > 360.0) {
      r.error(m.value_loc("angle_deg"), m.label("angle_deg") + " must be nonzero and at most 360 in magnitude, got " +
                                            m.value("angle_deg").Scalar());
      ok = false;
    } else {
      arc.angle = *angle_deg * (kPi / 180.0);
    }
  } else {
    ok = false;
  }
  return ok ? std::optional<ArcSpec>(arc) : std::nullopt;
}

ShapeSpec read_shape(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  ShapeSpec shape;
  shape.src = at;
  MapReader m(r, n, at, ctx + ": shape",
              std::vector<std::string>{"type", "radius", "outer_radius", "inner_radius", "width", "height"});
  if (!m.valid()) return shape;
  const auto type = m.choice("type", {"circle", "tube", "rectangle"}, true);
  if (!type) return shape;
  // Each type takes its own dimensions; a dimension of another type is most likely a wrong `type`.
  const std::map<std::string, std::vector<std::string>> dims = {
      {"circle", {"radius"}}, {"tube", {"outer_radius", "inner_radius"}}, {"rectangle", {"width", "height"}}};
  const auto& mine = dims.at(*type);
  for (const auto& key : m.keys())
    if (key != "type" && std::find(mine.begin(), mine.end(), key) == mine.end())
      m.not_allowed(key, "for a " + *type + " shape (it takes " + quoted_list(mine) + ")");
  if (*type == "circle") {
    shape.kind = ShapeSpec::Kind::Circle;
    shape.radius = m.number("radius", kPositive, true).value_or(0.0);
  } else if (*type == "tube") {
    shape.kind = ShapeSpec::Kind::Tube;
    const auto outer = m.number("outer_radius", kPositive, true);
    const auto inner = m.number("inner_radius", kNonNegative, true);
    if (outer && inner && !(*outer > *inner))
      r.error(m.value_loc("inner_radius"), m.prefix() + "inner_radius (" + m.value("inner_radius").Scalar() +
                                               ") must be smaller than outer_radius (" +
                                               m.value("outer_radius").Scalar() + ")");
    shape.outer_radius = outer.value_or(0.0);
    shape.inner_radius = inner.value_or(0.0);
  } else {
    shape.kind = ShapeSpec::Kind::Rectangle;
    shape.width = m.number("width", kPositive, true).value_or(0.0);
    shape.height = m.number("height", kPositive, true).value_or(0.0);
  }
  return shape;
}

SectionSpec read_section(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  static const std::vector<std::string> kDiag = {"EA", "GA2", "GA3", "GJ", "EI2", "EI3"};
  SectionSpec sec;
  sec.src = at;
  std::vector<std::string> known = kDiag;
  known.insert(known.end(), {"stiffness", "mass_per_length", "rotary_inertia", "material", "shape"});
  MapReader m(r, n, at, ctx + ": section", known);
  if (!m.valid()) return sec;

  // Which form: explicit (six diagonal terms, or a full matrix) or material + shape.
  std::vector<std::string> diag_given, diag_missing;
  for (const auto& k : kDiag) (m.has(k) ? diag_given : diag_missing).push_back(k);
  const bool has_matrix = m.has("stiffness");
  const bool explicit_form = !diag_given.empty() || has_matrix;
  const bool material_form = m.has("material") || m.has("shape");

  if (explicit_form && material_form) {
    const std::string key = m.has("material") ? "material" : "shape";
    r.error(m.key_loc(key), m.prefix() + "explicit stiffness (" +
                                quoted_list(has_matrix ? std::vector<std::string>{"stiffness"} : diag_given) +
                                ") and the material form ('material' + 'shape') are mutually exclusive");
  } else if (!explicit_form && !material_form) {
    r.error(m.loc(), m.prefix() + "missing stiffness: give 'material' + 'shape', or all of " + quoted_list(kDiag) +
                         ", or a 6x6 'stiffness' matrix");
  }
  if (!diag_given.empty() && has_matrix)
    r.error(m.key_loc("stiffness"), m.prefix() + "give either " + quoted_list(kDiag) +
                                        " or a full 'stiffness' matrix, not both");
  else if (!diag_given.empty() && !diag_missing.empty())
    r.error(m.loc(), m.prefix() + "explicit stiffness needs all of " + join(kDiag) + "; missing " + join(diag_missing));

  // Explicit values (read whenever present, so that every bad value is reported).
  Vec6 diag = Vec6::Zero();
  bool diag_ok = diag_missing.empty();
  for (size_t i = 0; i < kDiag.size(); ++i) {
    const auto v = m.number(kDiag[i], kPositive);
    if (v) diag[static_cast<int>(i)] = *v;
    else diag_ok = false;
  }
  if (diag_ok && !has_matrix) sec.stiffness = Mat6(diag.asDiagonal());
  if (has_matrix) {
    const auto k = read_matrix(r, m.value("stiffness"), m.value_loc("stiffness"), m.label("stiffness"), 6);
    if (k && check_spd(r, m.value_loc("stiffness"), m.label("stiffness"), *k) && diag_given.empty())
      sec.stiffness = Mat6(*k);
  }
  sec.mass_per_length = m.number("mass_per_length", kNonNegative);
  sec.rotary_inertia = m.vec3("rotary_inertia", false, kNonNegative);

  // Material form: the mass follows from the density, so explicit mass terms would contradict it.
  if (material_form) {
    for (const char* key : {"mass_per_length", "rotary_inertia"})
      if (m.has(key) && !explicit_form)
        m.not_allowed(key, "with 'material' (the mass comes from the material's density)");
    if (const auto mat = m.ref("material", "a material name", !explicit_form)) {
      sec.material = *mat;
      sec.material_src = m.value_loc("material");
    }
    if (m.has("shape"))
      sec.shape = read_shape(r, m.value("shape"), m.value_loc("shape"), m.ctx());
    else if (!explicit_form)
      m.missing("shape");
  }
  return sec;
}

BeamSpec read_beam(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                   const std::string& ctx, NameTable& names) {
  BeamSpec b;
  b.src = at;
  MapReader m(r, n, at, ctx,
              std::vector<std::string>{"name", "start", "end", "points", "arc", "elements", "z_axis", "section",
                                       "stations"});
  if (!m.valid()) return b;
  b.name = read_name(r, m, item, names);

  // Station by station: positions, section axes and sections together; nothing else describes the shape.
  if (m.has("stations")) {
    for (const char* key : {"start", "end", "points", "arc", "elements", "z_axis", "section"})
      if (m.has(key)) m.not_allowed(key, "together with 'stations' (each station gives its position and section)");
    b.stations_src = m.value_loc("stations");
    const YAML::Node list = m.value("stations");
    if (!list.IsSequence() || list.size() < 2) {
      r.error(b.stations_src, m.label("stations") + ": expected a list of at least 2 stations, got " + describe(list));
      return b;
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const SourceLoc st_at = r.value_loc(list[i], b.stations_src);
      const std::string st_ctx = m.ctx() + ".stations[" + std::to_string(i) + "]";
      MapReader sm(r, list[i], st_at, st_ctx, std::vector<std::string>{"position", "z_axis", "section"});
      if (!sm.valid()) continue;
      BeamStationSpec st;
      st.src = st_at;
      if (sm.require("position"))
        if (auto v = sm.vec3("position")) st.position = *v;
      if (sm.has("z_axis")) {
        st.z_axis = sm.vec3("z_axis");
        if (st.z_axis && st.z_axis->norm() == 0.0) {
          r.error(sm.value_loc("z_axis"), sm.label("z_axis") + " must be a nonzero vector");
          st.z_axis.reset();
        }
      }
      if (sm.require("section")) {
        st.section = read_section(r, sm.value("section"), sm.value_loc("section"), st_ctx);
        if (!st.section.material.empty())
          r.error(sm.value_loc("section"), sm.label("section") + ": a station's section is given explicitly "
                                                                  "(EA ... EI3 or stiffness), not by material and shape");
      }
      if (!b.stations.empty() && st.position == b.stations.back().position)
        r.error(st_at, st_ctx + ": same position as the previous station (zero-length element)");
      b.stations.push_back(st);
    }
    b.elements = static_cast<int>(b.stations.size()) - 1;
    return b;
  }

  // Geometry: exactly one of start + end, points, start + arc.
  const bool s = m.has("start"), e = m.has("end"), p = m.has("points"), a = m.has("arc");
  std::vector<std::string> forms;
  if (s && e) forms.push_back("'start' + 'end'");
  if (p) forms.push_back("'points'");
  if (s && a) forms.push_back("'start' + 'arc'");
  const std::string choices = "give exactly one of 'start' + 'end' (straight), 'points' (polyline), "
                              "'start' + 'arc' (circular arc) or 'stations'";
  if (forms.size() > 1) {
    r.error(m.key_loc(p ? "points" : "arc"), m.prefix() + "two geometry forms given (" + join(forms, " and ") +
                                                 "); " + choices);
  } else if (forms.size() == 1 && p) {
    for (const char* key : {"start", "end", "arc"})
      if (m.has(key)) m.not_allowed(key, "together with 'points'; " + choices);
  } else if (forms.empty()) {
    if (s)
      r.error(m.key_loc("start"), m.prefix() + "'start' needs 'end' (straight beam) or 'arc' (circular arc)");
    else if (e || a)
      r.error(m.key_loc(e ? "end" : "arc"), m.prefix() + "'" + (e ? "end" : "arc") + "' needs 'start'");
    else
      r.error(m.loc(), m.prefix() + "missing geometry: " + choices);
  }
  if (s)
    if (auto pt = read_point(r, m.value("start"), m.value_loc("start"), m.label("start"))) b.start = *pt;
  if (e) b.end = read_point(r, m.value("end"), m.value_loc("end"), m.label("end"));
  if (s && e && b.start.coords && b.end && b.end->coords && *b.start.coords == *b.end->coords)
    r.error(m.value_loc("end"), m.prefix() + "'end' is the same point as 'start' (zero length)");
  if (p) {
    b.points_src = m.value_loc("points");
    const YAML::Node pts = m.value("points");
    if (!pts.IsSequence()) {
      r.error(b.points_src, m.label("points") + ": expected a list of points (each a list of 3 numbers), got " +
                                describe(pts));
    } else if (pts.size() < 2) {
      r.error(b.points_src, m.label("points") + ": a polyline needs at least 2 points, got " +
                                std::to_string(pts.size()));
    } else {
      std::optional<Vec3> previous;  // the point just before this one, when it was readable
      for (size_t i = 0; i < pts.size(); ++i) {
        const YAML::Node pt = pts[i];
        const std::optional<Vec3> before = previous;
        previous.reset();
        const SourceLoc pt_at = r.value_loc(pt, b.points_src);
        const std::string label = m.label("points") + "[" + std::to_string(i) + "]";
        if (pt.IsScalar() && read_point(r, pt, pt_at, label)) {
          r.error(pt_at, label + ": point names are not allowed in 'points' (connect with 'start'/'end' instead)");
          continue;
        }
        if (pt.IsScalar()) continue;  // already reported by read_point
        const auto v = read_vec3(r, pt, pt_at, label);
        if (!v) continue;
        if (before && *v == *before)
          r.error(pt_at, label + " is the same as the previous point (zero-length segment)");
        previous = v;
        b.points.push_back(*v);
      }
      if (b.points.size() != pts.size()) b.points.clear();  // incomplete: do not pretend otherwise
    }
  }
  if (a) {
    b.arc = read_arc(r, m.value("arc"), m.value_loc("arc"), m.ctx());
    if (b.arc && s && b.start.coords) {
      const Vec3 d = *b.start.coords - b.arc->center;
      const double radius = (d - d.dot(b.arc->axis) * b.arc->axis).norm();
      if (radius <= 1e-12 * d.norm())
        r.error(m.value_loc("arc"), m.prefix() + "arc: radius is zero ('start' lies on the axis through 'center')");
    }
  }

  if (const auto ne = m.integer("elements", kAtLeastOne, true)) b.elements = *ne;
  if (m.has("elements")) b.elements_src = m.value_loc("elements");
  if (m.has("z_axis")) {
    b.z_axis = m.vec3("z_axis");
    if (b.z_axis && b.z_axis->norm() == 0.0) {
      r.error(m.value_loc("z_axis"), m.label("z_axis") + " must be a nonzero vector");
      b.z_axis.reset();
    }
  }
  if (m.require("section")) b.section = read_section(r, m.value("section"), m.value_loc("section"), m.ctx());
  return b;
}

RigidBodySpec read_body(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& item,
                        const std::string& ctx, NameTable& names) {
  RigidBodySpec body;
  body.src = at;
  MapReader m(r, n, at, ctx,
              std::vector<std::string>{"name", "mass", "inertia", "position", "orientation", "attached_to",
                                       "reference_point", "velocity", "angular_velocity"});
  if (!m.valid()) return body;
  body.name = read_name(r, m, item, names);
  if (const auto mass = m.number("mass", kPositive, true)) body.mass = *mass;

  // Inertia: a diagonal [Ixx, Iyy, Izz] or a full symmetric positive definite 3x3 matrix.
  if (m.require("inertia")) {
    const YAML::Node in = m.value("inertia");
    const SourceLoc in_at = m.value_loc("inertia");
    std::optional<Mat3> inertia;
    if (in.IsSequence() && in.size() > 0 && in[0].IsSequence()) {
      const auto full = read_matrix(r, in, in_at, m.label("inertia"), 3);
      if (full && check_spd(r, in_at, m.label("inertia"), *full)) inertia = Mat3(*full);
    } else if (in.IsSequence() && in.size() == 3) {
      if (const auto d = read_vec3(r, in, in_at, m.label("inertia"), kPositive)) inertia = Mat3(d->asDiagonal());
    } else {
      r.error(in_at, m.label("inertia") + ": expected a list of 3 numbers (principal moments) or a 3x3 matrix, got " +
                         (in.IsSequence() ? "a list of " + std::to_string(in.size()) : describe(in)));
    }
    if (inertia) {
      // No real mass distribution has one moment larger than the sum of the other two.
      const Vec3 d = inertia->diagonal();
      const char* names_xyz[] = {"Ixx", "Iyy", "Izz"};
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        if (d[i] > d[j] + d[k] + kTriangleTol * d.sum()) {
          r.error(in_at, m.label("inertia") + " violates the triangle inequality: " + names_xyz[i] + " = " + fmt(d[i]) +
                             " > " + names_xyz[j] + " + " + names_xyz[k] + " = " + fmt(d[j] + d[k]) +
                             " (no real body has such an inertia)");
          ok = false;
        }
      }
      if (ok) body.inertia = *inertia;
    }
  }
  if (const auto pos = m.vec3("position")) body.position = *pos;
  if (const auto p = m.vec3("reference_point")) body.reference_point = *p;
  if (const auto v = m.vec3("velocity")) body.velocity = *v;
  if (const auto w = m.vec3("angular_velocity")) body.angular_velocity = *w;
  if (body.reference_point && m.has("attached_to"))
    m.not_allowed("reference_point", "together with 'attached_to' (the body then moves with the point it is attached to)");
  if ((body.velocity || body.angular_velocity) && m.has("attached_to"))
    m.not_allowed(m.has("velocity") ? "velocity" : "angular_velocity",
                  "together with 'attached_to' (an attached body moves with its point)");
  if (m.has("orientation")) {
    // [w, x, y, z]; normalised here so that a rounded quaternion from a CAD export is accepted.
    if (const auto q = read_numbers(r, m.value("orientation"), m.value_loc("orientation"),
                                    m.label("orientation"), 4)) {
      if (q->norm() == 0.0)
        r.error(m.value_loc("orientation"), m.label("orientation") + " must be a nonzero quaternion [w, x, y, z]");
      else
        body.orientation = Quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]).normalized();
    }
  }
  if (const auto att = m.ref("attached_to", kPointName)) {
    body.attached_to = *att;
    body.attached_to_src = m.value_loc("attached_to");
  }
  return body;
}

std::optional<solver::TimeProfile> read_time_profile(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                                     const std::string& ctx, std::string& table_file);

JointSpec read_joint(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx,
                     std::vector<std::string>& names) {
  JointSpec j;
  j.src = at;
  MapReader m(r, n, at, ctx, std::vector<std::string>{"name", "type", "a", "b", "position", "axis", "x_axis",
                                                       "stiffness", "damping", "rest", "motion", "force"});
  if (!m.valid()) return j;
  if (const auto name = m.ref("name", "a joint name", true)) {
    j.name = *name;
    if (std::find(names.begin(), names.end(), j.name) != names.end())
      r.error(m.value_loc("name"), m.label("name") + ": duplicate joint name '" + j.name + "'");
    names.push_back(j.name);
  }
  if (const auto type = m.choice("type", {"fixed", "revolute", "prismatic", "cylindrical", "spherical", "universal",
                                          "planar"}, true))
    j.type = *type;
  if (const auto a = m.ref("a", "a point name or 'ground'", true)) j.a = *a, j.a_src = m.value_loc("a");
  if (const auto b = m.ref("b", kPointName, true)) j.b = *b, j.b_src = m.value_loc("b");
  if (j.b == "ground") r.error(j.b_src, m.label("b") + ": the ground can only be 'a'");
  j.position = m.vec3("position");
  if (const auto ax = m.vec3("axis")) {
    if (ax->norm() == 0.0) r.error(m.value_loc("axis"), m.label("axis") + " must be a nonzero vector");
    else j.axis = ax->normalized();
  }
  j.stiffness = m.number("stiffness", kNonNegative).value_or(0.0);
  j.damping = m.number("damping", kNonNegative).value_or(0.0);
  j.rest = m.number("rest").value_or(0.0);
  if (m.has("stiffness") || m.has("damping") || m.has("rest")) {
    j.stiffness_src = m.value_loc(m.has("stiffness") ? "stiffness" : m.has("damping") ? "damping" : "rest");
    if (!j.type.empty() && j.type != "revolute" && j.type != "prismatic")
      r.error(j.stiffness_src, m.prefix() + "stiffness, damping and rest are for revolute and prismatic joints, "
                               "not " + j.type);
  }
  for (const char* key : {"motion", "force"}) {
    if (!m.has(key)) continue;
    const SourceLoc loc = m.value_loc(key);
    if (!j.type.empty() && j.type != "revolute" && j.type != "prismatic") {
      r.error(loc, m.label(key) + ": joints are driven along their coordinate, which only revolute and prismatic "
                                  "joints have, not " + j.type);
      continue;
    }
    const bool motion = std::string(key) == "motion";
    auto p = read_time_profile(r, m.value(key), loc, m.label(key), motion ? j.motion_file : j.force_file);
    if (motion) j.motion = p, j.motion_src = loc;
    else j.force = p, j.force_src = loc;
  }
  if (m.has("motion") && m.has("force"))
    r.error(m.value_loc("force"), m.prefix() + "a joint takes either a prescribed 'motion' or a prescribed 'force', "
                                               "not both");
  if (m.has("motion") && m.has("rest"))
    m.not_allowed("rest", "for a driven joint (its spring acts about the prescribed motion)");
  if (const auto x = m.vec3("x_axis")) {
    if (x->norm() == 0.0 || x->normalized().cross(j.axis).norm() < 1e-6)
      r.error(m.value_loc("x_axis"), m.label("x_axis") + " must be nonzero and not parallel to the axis");
    else j.x_axis = x->normalized();
  }
  return j;
}

SupportSpec read_support(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  SupportSpec sup;
  sup.src = at;
  MapReader m(r, n, at, ctx, std::vector<std::string>{"point", "type"});
  if (!m.valid()) return sup;
  if (const auto pt = m.ref("point", kPointName, true)) {
    sup.point = *pt;
    sup.point_src = m.value_loc("point");
  }
  if (const auto type = m.choice("type", {"clamp", "pin"}))
    sup.kind = *type == "pin" ? SupportSpec::Kind::Pin : SupportSpec::Kind::Clamp;
  return sup;
}

// `surfaces:` item: {name, mesh, beam | beams | body} (beams: the branches of one soft part; body: ground for a
// static part). The mesh must exist (relative to the model file's folder);
// the beam or body name is checked against this file's items in read_model, once they are all read.
SurfaceSpec read_surface(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  SurfaceSpec sur;
  sur.src = at;
  MapReader m(r, n, at, ctx, std::vector<std::string>{"name", "mesh", "beam", "beams", "body"});
  if (!m.valid()) return sur;
  if (const auto name = m.string("name", true)) {
    sur.name = *name;
    if (name->empty()) r.error(m.value_loc("name"), m.label("name") + " must not be empty");
  }
  if (const auto mesh = m.string("mesh", true)) {
    sur.mesh = *mesh;
    sur.mesh_src = m.value_loc("mesh");
    std::filesystem::path file(*mesh);
    if (file.is_relative() && !r.file.empty()) file = std::filesystem::path(r.file).parent_path() / file;
    std::error_code ec;
    if (mesh->empty())
      r.error(sur.mesh_src, m.label("mesh") + " must name a mesh file");
    else if (!std::filesystem::is_regular_file(file, ec))
      r.error(sur.mesh_src, m.label("mesh") + ": no such file '" + file.string() + "' (relative paths are taken from "
                                "the model file's folder)");
  }
  const int n_targets = m.has("beam") + m.has("beams") + m.has("body");
  if (n_targets > 1) {
    const char* second = m.has("beam") && m.has("beams") ? "beams" : "body";
    m.not_allowed(second, std::string("together with '") + (m.has("beam") ? "beam" : "beams") +
                              "' (a surface is bound to one beam, to the beams of one branched part, or to one "
                              "rigid body)");
  } else if (n_targets == 0) {
    m.missing("beam', 'beams' or 'body", " (the beam a soft part is skinned onto, the beams a branched soft part "
                                         "became, the rigid body a rigid part moves with, or 'ground' for a part "
                                         "that stays in place)");
  } else if (m.has("beams")) {
    sur.target_src = m.value_loc("beams");
    const YAML::Node list = m.value("beams");
    if (!list.IsSequence() || list.size() == 0) {
      r.error(sur.target_src, m.label("beams") + ": expected a non-empty list of beam names (the branches of one "
                                                 "soft part), got " + (list.IsSequence() ? "an empty list" : describe(list)));
    } else {
      for (size_t i = 0; i < list.size(); ++i) {
        const YAML::Node b = list[i];
        const SourceLoc b_at = r.value_loc(b, sur.target_src);
        const std::string label = m.label("beams") + "[" + std::to_string(i) + "]";
        const auto name = read_ref(r, b, b_at, label, "a beam name");
        if (!name) continue;
        if (std::find(sur.beams.begin(), sur.beams.end(), *name) != sur.beams.end()) {
          r.error(b_at, label + ": beam '" + *name + "' is listed twice");
          continue;
        }
        sur.beams.push_back(*name);
        sur.beams_src.push_back(b_at);
      }
    }
  } else if (m.has("beam")) {
    if (const auto b = m.ref("beam", "a beam name")) sur.beam = *b, sur.target_src = m.value_loc("beam");
  } else {
    if (const auto b = m.ref("body", "a rigid body name or 'ground'")) sur.body = *b, sur.target_src = m.value_loc("body");
  }
  return sur;
}

// Knots (t, value) of a `table` or `spline` profile from a CSV file: two columns, an optional header
// line, '#' comments; every problem names the file and line.
bool read_profile_csv(Reader& r, const std::string& path, const SourceLoc& at, const std::string& label,
                      solver::TimeProfile& p) {
  std::filesystem::path file(path);
  if (file.is_relative() && !r.file.empty()) file = std::filesystem::path(r.file).parent_path() / file;
  std::ifstream in(file);
  if (!in) {
    r.error(at, label + ": cannot open the table '" + file.string() + "'");
    return false;
  }
  std::string line;
  int line_no = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ';', ',');
    if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');) {
      const size_t b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    const SourceLoc here{file.string(), line_no, 1};
    double t = 0.0, v = 0.0;
    const bool numeric = cells.size() >= 2 && parse_number(cells[0], t) == NumberKind::Finite &&
                         parse_number(cells[1], v) == NumberKind::Finite;
    if (!numeric) {
      if (p.knot_t.empty() && line_no == 1) continue;  // a header line
      r.error(here, "expected two finite numbers 'time, value' (used by " + label + ")");
      ok = false;
      continue;
    }
    if (cells.size() > 2) {
      r.error(here, "expected two columns 'time, value', got " + std::to_string(cells.size()) + " (used by " + label + ")");
      ok = false;
      continue;
    }
    if (!p.knot_t.empty() && t <= p.knot_t.back()) {
      r.error(here, "time " + fmt(t) + " s is not after the previous row's " + fmt(p.knot_t.back()) +
                        " s: a profile table must be strictly increasing in time (used by " + label + ")");
      ok = false;
      continue;
    }
    p.knot_t.push_back(t);
    p.knot_value.push_back(v);
  }
  if (ok && p.knot_t.size() < 2) {
    r.error(at, label + ": the table '" + file.string() + "' has " + std::to_string(p.knot_t.size()) +
                    " rows; a profile needs at least 2");
    ok = false;
  }
  return ok;
}

// A time history: `profile:` of a load, `motion:` or `force:` of a joint (dynamics; statics uses its final
// value times the load factor).
//   {type: constant, value}                                   (value 1 for a load profile)
//   {type: ramp | smooth | bang_bang | trapezoid | polynomial, start, end, from, to,
//    accel_fraction (trapezoid), order: 3 | 5 | 7 (polynomial)}
//   {type: sine, frequency, phase, amplitude, offset}
//   {type: spline | table, points: [[t, value], ...] or file: CSV, ends: rest | natural (spline),
//    interpolation: linear | cubic (table)}
// `table_file` receives the `file:` of a table or spline profile as written (relative to the model file).
std::optional<solver::TimeProfile> read_time_profile(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                                     const std::string& ctx, std::string& table_file) {
  MapReader m(r, n, at, ctx, std::vector<std::string>{"type", "value", "start", "end", "from", "to", "frequency",
                                                       "phase", "amplitude", "offset", "accel_fraction", "order",
                                                       "points", "file", "ends", "interpolation"});
  if (!m.valid()) return std::nullopt;
  using K = solver::TimeProfile::Kind;
  static const std::vector<std::pair<std::string, K>> kKinds = {
      {"constant", K::Constant},   {"ramp", K::Ramp},         {"smooth", K::Smooth},
      {"sine", K::Sine},           {"bang_bang", K::BangBang}, {"trapezoid", K::Trapezoid},
      {"polynomial", K::Polynomial}, {"spline", K::Spline},   {"table", K::Table}};
  std::vector<std::string> names;
  for (const auto& k : kKinds) names.push_back(k.first);
  const auto type = m.choice("type", names, true);
  if (!type) return std::nullopt;
  solver::TimeProfile p;
  for (const auto& k : kKinds)
    if (k.first == *type) p.kind = k.second;
  const bool window = p.kind == K::Ramp || p.kind == K::Smooth || p.kind == K::BangBang || p.kind == K::Trapezoid ||
                      p.kind == K::Polynomial;
  const bool knots = p.kind == K::Spline || p.kind == K::Table;
  const std::string for_type = "for a " + *type + " profile";
  auto only_for = [&](const std::vector<std::string>& keys, bool allowed) {
    for (const auto& key : keys)
      if (!allowed && m.has(key)) m.not_allowed(key, for_type);
  };
  only_for({"value"}, p.kind == K::Constant);
  only_for({"start", "end", "from", "to"}, window);
  only_for({"frequency", "phase", "amplitude", "offset"}, p.kind == K::Sine);
  only_for({"accel_fraction"}, p.kind == K::Trapezoid);
  only_for({"order"}, p.kind == K::Polynomial);
  only_for({"points", "file"}, knots);
  only_for({"ends"}, p.kind == K::Spline);
  only_for({"interpolation"}, p.kind == K::Table);
  bool ok = true;
  if (p.kind == K::Constant) p.to = m.number("value").value_or(1.0);
  if (window) {
    p.start = m.number("start", kNonNegative).value_or(0.0);
    p.end = m.number("end", kPositive, true).value_or(p.start + 1.0);
    if (m.has("end") && p.end <= p.start) {
      r.error(m.value_loc("end"), m.label("end") + " must be after start (" + fmt(p.start) + " s)");
      ok = false;
    }
    p.from = m.number("from").value_or(0.0);
    p.to = m.number("to").value_or(1.0);
  }
  if (p.kind == K::Trapezoid) {
    p.accel_fraction = m.number("accel_fraction", kPositive).value_or(1.0 / 3.0);
    if (p.accel_fraction > 0.5) {
      r.error(m.value_loc("accel_fraction"), m.label("accel_fraction") +
                                                 " must be at most 0.5 (acceleration and deceleration fill the window)");
      ok = false;
    }
  }
  if (p.kind == K::Polynomial) {
    p.order = m.integer("order", kAtLeastOne).value_or(5);
    if (p.order != 3 && p.order != 5 && p.order != 7) {
      r.error(m.value_loc("order"), m.label("order") + " must be 3, 5 or 7 (smoothsteps continuous in the "
                                                       "first, second or third derivative)");
      ok = false;
    }
  }
  if (p.kind == K::Sine) {
    p.frequency = m.number("frequency", kPositive, true).value_or(1.0);
    p.phase = m.number("phase").value_or(0.0);
    p.amplitude = m.number("amplitude").value_or(1.0);
    p.offset = m.number("offset").value_or(0.0);
  }
  if (knots) {
    if (m.has("points") == m.has("file")) {
      r.error(at, m.prefix() + "give the knots either as 'points: [[t, value], ...]' or as 'file: table.csv'");
      return std::nullopt;
    }
    if (m.has("file")) {
      if (const auto path = m.string("file", true)) {
        table_file = *path;
        ok = read_profile_csv(r, *path, m.value_loc("file"), m.label("file"), p) && ok;
      }
    } else {
      const YAML::Node pts = m.value("points");
      if (!pts.IsSequence() || pts.size() < 2) {
        r.error(m.value_loc("points"), m.label("points") + ": expected a list of at least 2 [time, value] pairs, got " +
                                           describe(pts));
        return std::nullopt;
      }
      for (size_t i = 0; i < pts.size(); ++i) {
        const YAML::Node pt = pts[i];
        const std::string lab = m.label("points") + "[" + std::to_string(i) + "]";
        const auto tv = read_numbers(r, pt, r.value_loc(pt, m.value_loc("points")), lab, 2, kAnyNumber);
        if (!tv) {
          ok = false;
          continue;
        }
        if (!p.knot_t.empty() && (*tv)[0] <= p.knot_t.back()) {
          r.error(r.value_loc(pt, m.value_loc("points")),
                  lab + ": time " + fmt((*tv)[0]) + " s is not after the previous point's " + fmt(p.knot_t.back()) +
                      " s: profile points must be strictly increasing in time");
          ok = false;
          continue;
        }
        p.knot_t.push_back((*tv)[0]);
        p.knot_value.push_back((*tv)[1]);
      }
    }
    if (ok && !p.knot_t.empty() && p.knot_t.front() < 0.0) {
      r.error(at, m.prefix() + "the first knot is at " + fmt(p.knot_t.front()) + " s; times start at 0");
      ok = false;
    }
    const auto ends = p.kind == K::Spline ? m.choice("ends", {"rest", "natural"}) : std::nullopt;
    const auto interp = p.kind == K::Table ? m.choice("interpolation", {"linear", "cubic"}) : std::nullopt;
    if (interp && *interp == "cubic") p.kind = K::Spline;
    if (ok && p.kind == K::Spline) solver::make_spline(p, ends ? *ends == "rest" : !interp);
  }
  if (!ok) return std::nullopt;
  return p;
}

LoadSpec read_load(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  LoadSpec load;
  load.src = at;
  MapReader m(r, n, at, ctx,
              std::vector<std::string>{"type", "point", "beam", "value", "follower", "profile", "stress", "stations"});
  if (!m.valid()) return load;
  if (m.has("profile")) {
    load.profile_src = m.value_loc("profile");
    if (auto p = read_time_profile(r, m.value("profile"), m.value_loc("profile"), m.label("profile"), load.profile_file))
      load.profile = *p;
  }
  static const std::vector<std::pair<std::string, LoadSpec::Kind>> kKinds = {
      {"force", LoadSpec::Kind::PointForce},
      {"moment", LoadSpec::Kind::PointMoment},
      {"gravity", LoadSpec::Kind::Gravity},
      {"distributed_force", LoadSpec::Kind::DistributedForce},
      {"distributed_moment", LoadSpec::Kind::DistributedMoment},
      {"active_stress", LoadSpec::Kind::ActiveStress}};
  std::vector<std::string> names;
  for (const auto& k : kKinds) names.push_back(k.first);
  const auto type = m.choice("type", names, true);
  if (type)
    for (const auto& k : kKinds)
      if (k.first == *type) load.kind = k.second;

  // The target depends on the type: a point, a beam, or nothing (gravity acts on everything).
  if (type) {
    const bool point_load = load.kind == LoadSpec::Kind::PointForce || load.kind == LoadSpec::Kind::PointMoment;
    const bool gravity = load.kind == LoadSpec::Kind::Gravity;
    const std::string what = gravity ? "for gravity" : "for a " + *type + " load";
    if (point_load) {
      if (m.has("beam")) m.not_allowed("beam", what + " (it acts at a 'point')");
      if (const auto pt = m.ref("point", kPointName, true)) {
        load.point = *pt;
        load.target_src = m.value_loc("point");
      }
    } else if (!gravity) {
      if (m.has("point")) m.not_allowed("point", what + " (it acts along a 'beam')");
      if (const auto beam = m.ref("beam", "a beam name", true)) {
        load.beam = *beam;
        load.target_src = m.value_loc("beam");
      }
    } else {
      for (const char* key : {"point", "beam", "follower"})
        if (m.has(key)) m.not_allowed(key, what);
    }
  } else {
    // Unknown type: still check the types of what is there.
    m.ref("point", kPointName);
    m.ref("beam", "a beam name");
  }
  if (type && load.kind == LoadSpec::Kind::ActiveStress) {
    // An internal stress of the section: no value, no follower flag (it lives in the section frame).
    for (const char* key : {"value", "follower"})
      if (m.has(key)) m.not_allowed(key, "for an active_stress load (give 'stress': [N, V2, V3, T, M2, M3])");
    if (m.require("stress"))
      if (const auto s = read_numbers(r, m.value("stress"), m.value_loc("stress"), m.label("stress"), 6))
        load.stress = *s;
    if (m.has("stations")) {
      load.stations_src = m.value_loc("stations");
      if (const auto k = read_numbers(r, m.value("stations"), load.stations_src, m.label("stations"), 2)) {
        if ((*k)[0] != std::floor((*k)[0]) || (*k)[1] != std::floor((*k)[1]) || (*k)[0] < 0 || (*k)[1] <= (*k)[0])
          r.error(load.stations_src, m.label("stations") + ": expected [first, last], whole station indices with "
                                                           "first < last");
        else
          load.first_station = static_cast<int>((*k)[0]), load.last_station = static_cast<int>((*k)[1]);
      }
    }
    return load;
  }
  if (m.has("stress")) m.not_allowed("stress", "here (it is for an active_stress load)");
  if (m.has("stations")) m.not_allowed("stations", "here (it is for an active_stress load)");
  if (const auto v = m.vec3("value", true)) load.value = *v;
  if (!(type && load.kind == LoadSpec::Kind::Gravity))
    if (const auto f = m.boolean("follower")) load.follower = *f;
  return load;
}

void read_analysis(Reader& r, const YAML::Node& n, const SourceLoc& at, AnalysisSpec& an) {
  an.src = at;
  an.statics.src = at;
  static const std::vector<std::string> kStatic = {"load_steps", "max_load_steps", "min_step", "max_iterations",
                                                   "residual_tolerance", "increment_tolerance"};
  static const std::vector<std::string> kDynamic = {"duration", "step", "output_interval", "rho_inf",
                                                    "max_iterations", "tolerance", "adaptive", "min_step",
                                                    "error_tolerance", "initial_state"};
  std::vector<std::string> known = {"type"};
  for (const auto* list : {&kStatic, &kDynamic})
    for (const auto& k : *list)
      if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
  MapReader m(r, n, at, "analysis", known);
  if (!m.valid()) return;
  if (const auto type = m.choice("type", {"static", "dynamic"})) an.type = *type;
  const bool dynamic = an.type == "dynamic";
  // Keys of the other analysis type are errors, so a setting is never silently ignored.
  for (const auto& k : m.keys()) {
    const bool in_static = std::find(kStatic.begin(), kStatic.end(), k) != kStatic.end();
    const bool in_dynamic = std::find(kDynamic.begin(), kDynamic.end(), k) != kDynamic.end();
    if (k != "type" && (dynamic ? !in_dynamic : !in_static))
      m.not_allowed(k, std::string("for a ") + (dynamic ? "dynamic" : "static") + " analysis");
  }
  if (dynamic) {
    DynamicAnalysisSpec& d = an.dynamics;
    d.duration = m.number("duration", kPositive, true).value_or(0.0);
    d.step = m.number("step", kPositive, true).value_or(0.0);
    d.output_interval = m.number("output_interval", kNonNegative).value_or(0.0);
    d.rho_inf = m.number("rho_inf", Range{0.0, 1.0, false, false}).value_or(d.rho_inf);
    d.max_iterations = m.integer("max_iterations", kAtLeastOne).value_or(d.max_iterations);
    d.tolerance = m.number("tolerance", kPositive).value_or(d.tolerance);
    d.adaptive = m.boolean("adaptive").value_or(d.adaptive);
    d.min_step = m.number("min_step", kPositive).value_or(d.min_step);
    d.error_tolerance = m.number("error_tolerance", kNonNegative).value_or(d.error_tolerance);
    if (const auto init = m.choice("initial_state", {"rest", "static"})) d.initial_state = *init;
    if (d.error_tolerance > 0.0 && !d.adaptive)
      r.error(m.value_loc("error_tolerance"), m.label("error_tolerance") + " needs 'adaptive: true' (it sizes the step)");
    if (d.step > 0.0 && d.duration > 0.0 && d.step > d.duration)
      r.error(m.value_loc("step"), m.label("step") + " must not exceed the duration");
    return;
  }
  StaticAnalysisSpec& st = an.statics;
  st.load_steps = m.integer("load_steps", kAtLeastOne).value_or(st.load_steps);
  st.max_load_steps = m.integer("max_load_steps", kAtLeastOne).value_or(st.max_load_steps);
  st.min_step = m.number("min_step", Range{0.0, 1.0, true, false}).value_or(st.min_step);
  st.max_iterations = m.integer("max_iterations", kAtLeastOne).value_or(st.max_iterations);
  st.residual_tolerance = m.number("residual_tolerance", kPositive).value_or(st.residual_tolerance);
  st.increment_tolerance = m.number("increment_tolerance", kPositive).value_or(st.increment_tolerance);
}

void read_outputs(Reader& r, const YAML::Node& n, const SourceLoc& at, OutputSpec& out) {
  out.src = at;
  MapReader m(r, n, at, "outputs", std::vector<std::string>{"points", "all_steps", "png_plots"});
  if (!m.valid()) return;
  if (m.has("points")) {
    out.points_src = m.value_loc("points");
    const YAML::Node pts = m.value("points");
    if (!pts.IsSequence()) {
      r.error(out.points_src, m.label("points") + ": expected a list of point names, got " + describe(pts));
    } else {
      for (size_t i = 0; i < pts.size(); ++i) {
        const YAML::Node p = pts[i];
        if (const auto s = read_ref(r, p, r.value_loc(p, out.points_src),
                                    m.label("points") + "[" + std::to_string(i) + "]", kPointName))
          out.points.push_back(*s);
      }
    }
  }
  out.all_steps = m.boolean("all_steps").value_or(out.all_steps);
  out.png_plots = m.boolean("png_plots").value_or(out.png_plots);
}

void read_materials(Reader& r, const YAML::Node& n, const SourceLoc& at, Spec& spec) {
  MapReader all(r, n, at, "materials", std::nullopt);
  if (!all.valid()) return;
  for (const auto& name : all.keys()) {
    MaterialSpec mat;
    mat.name = name;
    mat.src = all.value_loc(name);
    if (!is_name_text(name))
      r.error(all.key_loc(name), "materials: '" + name + "' is not a material name: names are non-empty and "
                                 "contain no spaces");
    MapReader m(r, all.value(name), mat.src, "materials '" + name + "'",
                std::vector<std::string>{"E", "nu", "G", "density"});
    if (!m.valid()) {
      spec.materials[name] = mat;  // known, though unusable: no "unknown material" on top of this error
      continue;
    }
    mat.E = m.number("E", kPositive, true).value_or(0.0);
    mat.nu = m.number("nu", Range{-1.0, 0.5, true, true});
    mat.G = m.number("G", kPositive);
    if (!m.has("nu") && !m.has("G"))
      r.error(m.loc(), m.prefix() + "missing required key 'nu' or 'G' (give at least one)");
    mat.density = m.number("density", kNonNegative).value_or(0.0);
    spec.materials[name] = mat;
  }
}

// Calls `item(node, index, loc)` for each element of the list under `key`.
template <class F>
void for_each_item(Reader& r, MapReader& top, const std::string& key, F item) {
  if (!top.has(key)) return;
  const YAML::Node list = top.value(key);
  const SourceLoc at = top.value_loc(key);
  if (!list.IsSequence()) {
    r.error(at, key + ": expected a list, got " + describe(list));
    return;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    item(e, i, r.value_loc(e, at));
  }
}

// Every surface names a beam or rigid body of this file (or the ground), and each beam carries at most one surface (its
// soft part; rigid bodies may carry several).
void check_surface_targets(Reader& r, const Spec& spec) {
  std::vector<std::string> beams, bodies;
  for (const auto& b : spec.beams) beams.push_back(b.name);
  for (const auto& b : spec.bodies) bodies.push_back(b.name);
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  std::map<std::string, size_t> beam_surface;
  for (size_t i = 0; i < spec.surfaces.size(); ++i) {
    const SurfaceSpec& s = spec.surfaces[i];
    const std::string ctx = "surfaces[" + std::to_string(i) + "]" + (s.name.empty() ? "" : " '" + s.name + "'");
    if (s.on_ground()) continue;  // the ground, as in joints' 'a: ground'
    const bool to_beam = s.body.empty();
    // Targets with their places: one beam, each of `beams`, or one body.
    std::vector<std::pair<std::string, SourceLoc>> targets;
    if (!s.beams.empty())
      for (size_t k = 0; k < s.beams.size(); ++k) targets.emplace_back(s.beams[k], s.beams_src[k]);
    else if (!(to_beam ? s.beam : s.body).empty())
      targets.emplace_back(to_beam ? s.beam : s.body, s.target_src);
    const auto& own = to_beam ? beams : bodies;
    const auto& other = to_beam ? bodies : beams;
    for (const auto& [target, at] : targets) {
      if (has(own, target)) {
        if (to_beam) {
          const auto [it, first] = beam_surface.emplace(target, i);
          if (!first)
            r.error(at, ctx + ": beam '" + target + "' already carries surfaces[" + std::to_string(it->second) +
                            "]; a beam is skinned with one soft part");
        }
        continue;
      }
      if (has(other, target)) {
        r.error(at, ctx + ": '" + target + "' is a " + (to_beam ? "rigid body" : "beam") + ", not a " +
                        (to_beam ? "beam (write 'body: " : "rigid body (write 'beam: ") + target + "')");
        continue;
      }
      const std::string guess = closest_match(target, own);
      r.error(at, ctx + ": unknown " + (to_beam ? "beam" : "rigid body") + " '" + target + "'" +
                      (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                      (own.empty() ? std::string("; the model has no ") + (to_beam ? "beams" : "rigid bodies")
                                   : "; known: " + join(own)));
    }
  }
}

void read_model(Reader& r, const YAML::Node& root, Spec& spec) {
  const SourceLoc at = r.value_loc(root, SourceLoc{r.file, 1, 1});
  if (!root.IsMap()) {
    r.error(at, "expected the model as a map of sections (title, materials, beams, rigid_bodies, supports, loads, "
                "analysis, outputs), got " + describe(root));
    return;
  }
  MapReader top(r, root, at, "",
                std::vector<std::string>{"title", "materials", "beams", "rigid_bodies", "supports", "loads",
                                         "joints", "analysis", "outputs", "surfaces"});
  if (const auto t = top.string("title")) spec.title = *t;
  if (top.has("materials")) read_materials(r, top.value("materials"), top.value_loc("materials"), spec);

  NameTable names;
  for_each_item(r, top, "beams", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.beams.push_back(read_beam(r, n, loc, "beams[" + std::to_string(i) + "]", item_ctx("beams", i, n), names));
  });
  for_each_item(r, top, "rigid_bodies", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.bodies.push_back(read_body(r, n, loc, "rigid_bodies[" + std::to_string(i) + "]",
                                    item_ctx("rigid_bodies", i, n), names));
  });
  std::vector<std::string> joint_names;
  for_each_item(r, top, "joints", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.joints.push_back(read_joint(r, n, loc, "joints[" + std::to_string(i) + "]", joint_names));
  });
  for_each_item(r, top, "supports", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.supports.push_back(read_support(r, n, loc, "supports[" + std::to_string(i) + "]"));
  });
  for_each_item(r, top, "loads", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.loads.push_back(read_load(r, n, loc, "loads[" + std::to_string(i) + "]"));
  });
  if (top.has("analysis")) read_analysis(r, top.value("analysis"), top.value_loc("analysis"), spec.analysis);
  if (top.has("outputs")) read_outputs(r, top.value("outputs"), top.value_loc("outputs"), spec.outputs);
  for_each_item(r, top, "surfaces", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.surfaces.push_back(read_surface(r, n, loc, item_ctx("surfaces", i, n)));
  });
  check_surface_targets(r, spec);

  // Material names are the one cross-reference checked here: they live in this file's own table.
  std::vector<std::string> known;
  for (const auto& [name, mat] : spec.materials) known.push_back(name);
  for (size_t i = 0; i < spec.beams.size(); ++i) {
    const SectionSpec& sec = spec.beams[i].section;
    if (sec.material.empty() || spec.materials.count(sec.material)) continue;
    const std::string guess = closest_match(sec.material, known);
    std::string ctx = "beams[" + std::to_string(i) + "]";
    if (!spec.beams[i].name.empty()) ctx += " '" + spec.beams[i].name + "'";
    r.error(sec.material_src, ctx + ": section: unknown material '" + sec.material + "'" +
                                  (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                                  (known.empty() ? "; no materials are defined" : "; known: " + join(known)));
  }
}

/// Records where each document starts, and nothing else. yaml-cpp 0.7's YAML::LoadAll loops forever,
/// allocating until the process is killed, on a token the parser cannot place (a stray ',' at block level;
/// jbeder/yaml-cpp#1040, fixed upstream by #1319): it keeps reporting empty documents at the same place.
/// Driving the parser ourselves with this probe lets us see that and stop.
struct DocumentProbe : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

std::optional<YAML::Node> parse_yaml_document(const std::string& yaml, const std::string& name, DiagnosticSink& sink,
                                              const std::string& what) {
  Reader r{name, sink};
  const std::string empty = "the " + what + " is empty; expected a map of sections (title, materials, beams, "
                            "rigid_bodies, supports, loads, analysis, outputs)";
  YAML::Node root;
  try {
    // Syntax first, over every document, without building nodes (see DocumentProbe for why).
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    DocumentProbe probe;
    while (probe.starts.size() < 1000 && parser.HandleNextDocument(probe)) {
      const size_t n = probe.starts.size();
      if (n >= 2 && probe.starts[n - 1].pos == probe.starts[n - 2].pos) {  // no progress: a token it cannot place
        const YAML::Mark& at = probe.starts[n - 1];
        const std::string token = at.pos >= 0 && static_cast<size_t>(at.pos) < yaml.size()
                                      ? std::string(1, yaml[static_cast<size_t>(at.pos)]) : std::string();
        r.error(r.loc(at), "YAML syntax error: unexpected '" + token + "'");
        return std::nullopt;
      }
    }
    if (probe.starts.empty()) {
      r.error(SourceLoc{name}, empty);
      return std::nullopt;
    }
    if (probe.starts.size() > 1)
      r.error(r.loc(probe.starts[1]), "the file holds " + std::to_string(probe.starts.size()) +
                                          " YAML documents; a " + what + " holds exactly one");
    root = YAML::Load(yaml);  // the first document only
  } catch (const YAML::Exception& e) {  // ParserException and its kin carry the place of the problem
    r.error(r.loc(e.mark), "YAML syntax error: " + e.msg);
    return std::nullopt;
  } catch (const std::exception& e) {
    r.error(SourceLoc{name}, std::string("cannot parse the file: ") + e.what());
    return std::nullopt;
  }
  if (root.IsNull()) {
    r.error(SourceLoc{name, 1, 1}, empty);
    return std::nullopt;
  }
  return root;
}

Spec read_spec_from_node(const YAML::Node& root, const std::string& name, DiagnosticSink& sink) {
  Spec spec;
  spec.file = name;
  Reader r{name, sink};
  try {
    read_model(r, root, spec);
  } catch (const std::exception& e) {  // a yaml-cpp surprise must not escape as a crash
    r.error(SourceLoc{name}, std::string("internal error while reading the model: ") + e.what());
  }
  return spec;
}

Spec read_spec_from_string(const std::string& yaml, const std::string& name, DiagnosticSink& sink) {
  const std::optional<YAML::Node> root = parse_yaml_document(yaml, name, sink, "model file");
  if (!root) {
    Spec spec;
    spec.file = name;
    return spec;
  }
  return read_spec_from_node(*root, name, sink);
}

Spec read_spec(const std::string& path, DiagnosticSink& sink) {
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  std::ifstream in;
  if (regular) in.open(path, std::ios::binary);
  if (!regular || !in) {
    Spec spec;
    spec.file = path;
    const bool exists = std::filesystem::exists(path, ec);
    sink.error(SourceLoc{path}, !exists   ? "cannot open model file '" + path + "': no such file"
                                : !regular ? "cannot open model file '" + path + "': not a regular file"
                                           : "cannot open model file '" + path + "': permission denied or unreadable");
    return spec;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    Spec spec;
    spec.file = path;
    sink.error(SourceLoc{path}, "cannot read model file '" + path + "'");
    return spec;
  }
  return read_spec_from_string(text.str(), path, sink);
}

}  // namespace rf::model
