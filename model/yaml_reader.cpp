// model/yaml_reader.cpp — strict YAML values and maps for the model reader.
#include "model/yaml_reader.hpp"

#include "common/format_number.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace rf::model::detail {

namespace {
constexpr double kSymmetryTol = 1e-9;  // relative, for stiffness and inertia matrices
}  // namespace


std::string fmt(double v) { return format_number(v); }

std::string join(const std::vector<std::string>& words, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i) s += (i ? sep : "") + words[i];
  return s;
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::vector<std::string> q;
  for (const auto& w : words) q.push_back("'" + w + "'");
  return join(q);
}

// Quoted ('...', "...") or !!str-tagged scalars are strings whatever they contain.
bool is_explicit_string(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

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


std::optional<double> read_number(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                                  const Range& range) {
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
                            const Range& range) {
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
                                            const std::string& label, int size, const Range& range) {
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
                              const Range& range) {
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
// MapReader

MapReader::MapReader(Reader& r, const YAML::Node& node, const SourceLoc& at, std::string ctx,
                     std::vector<const KeyTable*> tables)
    : r_(r), loc_(at), ctx_(std::move(ctx)), tables_(std::move(tables)) {
  if (!node.IsMap()) {
    r_.error(loc_, prefix() + "expected a map, got " + describe(node));
    return;
  }
  std::vector<std::string> known;
  for (const KeyTable* table : tables_)
    for (const std::string& name : table->names())
      if (std::find(known.begin(), known.end(), name) == known.end()) known.push_back(name);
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
    if (!tables_.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string guess = closest_match(name, known);
      r_.error(key_at, prefix() + "unknown key '" + name + "'" +
                           (guess.empty() ? " (valid keys: " + join(known) + ")"
                                          : " (did you mean '" + guess + "'?)"));
      continue;
    }
    entries_.push_back({name, key_at, it->second});
  }
}

void MapReader::prefer(const KeyTable& table) {
  tables_.erase(std::remove(tables_.begin(), tables_.end(), &table), tables_.end());
  tables_.insert(tables_.begin(), &table);
}

const Key& MapReader::key(const std::string& name) const {
  for (const KeyTable* table : tables_)
    if (const Key* k = table->find(name)) return *k;
  throw std::logic_error("the key table of '" + ctx_ + "' has no key '" + name + "'");
}

const Key& MapReader::key_of(const std::string& name, ValueType type) const {
  const Key& k = key(name);
  if (k.type != type)
    throw std::logic_error("'" + name + "' of '" + ctx_ + "' is read as another type than its key table says");
  return k;
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e.key);
  return k;
}

SourceLoc MapReader::value_loc(const std::string& key) const {
  const Entry* e = find(key);
  return r_.value_loc(e->value, e->key_loc);
}

void MapReader::missing(const std::string& key, const std::string& hint) const {
  r_.error(loc_, prefix() + "missing required key '" + key + "'" + hint);
}

bool MapReader::require(const std::string& key) const {
  if (!has(key)) missing(key);
  return has(key);
}

void MapReader::not_allowed(const std::string& key, const std::string& why) const {
  r_.error(key_loc(key), prefix() + "'" + key + "' is not allowed " + why);
}

std::optional<double> MapReader::number(const std::string& key, bool required) {
  const Range& range = key_of(key, ValueType::Number).range;
  if (!present(key, required)) return std::nullopt;
  return read_number(r_, value(key), value_loc(key), label(key), range);
}

std::optional<double> MapReader::number_within(const std::string& key, const Range& first) {
  const bool required = key_of(key, ValueType::Number).always_required;
  if (!present(key, required)) return std::nullopt;
  return read_number(r_, value(key), value_loc(key), label(key), first);
}

double MapReader::number_or_default(const std::string& key) {
  const double fallback = std::get<double>(key_of(key, ValueType::Number).fallback);
  return number(key).value_or(fallback);
}

std::optional<int> MapReader::integer(const std::string& key, bool required) {
  const Range& range = key_of(key, ValueType::Integer).range;
  if (!present(key, required)) return std::nullopt;
  return read_int(r_, value(key), value_loc(key), label(key), range);
}

std::optional<int> MapReader::integer_within(const std::string& key, const Range& first) {
  const bool required = key_of(key, ValueType::Integer).always_required;
  if (!present(key, required)) return std::nullopt;
  return read_int(r_, value(key), value_loc(key), label(key), first);
}

int MapReader::integer_or_default(const std::string& key) {
  const int fallback = std::get<int>(key_of(key, ValueType::Integer).fallback);
  return integer(key).value_or(fallback);
}

std::optional<bool> MapReader::boolean(const std::string& key) {
  const bool required = key_of(key, ValueType::Boolean).always_required;
  if (!present(key, required)) return std::nullopt;
  return read_bool(r_, value(key), value_loc(key), label(key));
}

bool MapReader::boolean_or_default(const std::string& key) {
  const bool fallback = std::get<bool>(key_of(key, ValueType::Boolean).fallback);
  return boolean(key).value_or(fallback);
}

std::optional<std::string> MapReader::string(const std::string& key, bool required) {
  key_of(key, ValueType::String);
  return string_value(key, required);
}

std::optional<std::string> MapReader::string_value(const std::string& key, bool required) {
  if (!present(key, required)) return std::nullopt;
  return read_string(r_, value(key), value_loc(key), label(key));
}

std::optional<std::string> MapReader::ref(const std::string& key, const std::string& what, bool required) {
  key_of(key, ValueType::String);
  if (!present(key, required)) return std::nullopt;
  return read_ref(r_, value(key), value_loc(key), label(key), what);
}

std::optional<Vec3> MapReader::vec3(const std::string& key, bool required) {
  const Range& range = key_of(key, ValueType::List).range;
  if (!present(key, required)) return std::nullopt;
  return read_vec3(r_, value(key), value_loc(key), label(key), range);
}

Vec3 MapReader::vec3_or_default(const std::string& key) {
  const std::vector<double>& fallback = std::get<std::vector<double>>(key_of(key, ValueType::List).fallback);
  return vec3(key).value_or(Vec3(fallback.at(0), fallback.at(1), fallback.at(2)));
}

std::optional<std::string> MapReader::choice(const std::string& key, bool required) {
  return choice_among(key, key_of(key, ValueType::Choice).choices, required);
}

std::optional<std::string> MapReader::choice_among(const std::string& key, const std::vector<std::string>& valid,
                                                   bool required) {
  const auto s = string_value(key, required);
  if (!s) return std::nullopt;
  if (std::find(valid.begin(), valid.end(), *s) != valid.end()) return s;
  const std::string guess = closest_match(*s, valid);
  r_.error(value_loc(key), prefix() + "unknown " + key + " '" + *s + "'" +
                               (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; valid: " + join(valid));
  return std::nullopt;
}

const MapReader::Entry* MapReader::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

bool MapReader::present(const std::string& key, bool required) const {
  if (has(key)) return true;
  if (required) missing(key);
  return false;
}

}  // namespace rf::model::detail
