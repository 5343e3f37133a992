// model/yaml_reader.hpp — strict reading of YAML values for the model reader: scalars resolved as YAML 1.2's
// core schema does, typed values checked against their range, and maps checked against their key table
// (model/key_table.hpp), each problem reported with file:line:col and the value's path.
#pragma once
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/types.hpp"
#include "model/key_table.hpp"

namespace rf::model::detail {

// ---------------------------------------------------------------------------------------------
// Text for messages

/// Shortest text that reads back as the same double.
std::string fmt(double v);
std::string join(const std::vector<std::string>& words, const std::string& sep = ", ");
/// 'a', 'b', 'c'
std::string quoted_list(const std::vector<std::string>& words);

// ---------------------------------------------------------------------------------------------
// Scalars. yaml-cpp keeps every scalar as text; we resolve it as the YAML 1.2 core schema does (and as
// the JSON-Schema tools reading the same file do), so that `E: "2e11"` is a string, not a number.

/// Quoted ('...', "...") or !!str-tagged scalars are strings whatever they contain.
bool is_explicit_string(const YAML::Node& n);

enum class NumberKind { NotNumber, Finite, NonFinite, OutOfRange };
NumberKind parse_number(const std::string& text, double& value);
bool is_plain_bool(const std::string& s, bool& value);
/// A scalar that YAML resolves to a string (not a number or boolean).
bool is_string_scalar(const YAML::Node& n);
/// Non-empty and without spaces.
bool is_name_text(const std::string& s);

/// "a map", "the number 3", ... for "expected X, got Y".
std::string describe(const YAML::Node& n);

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
                                  const Range& range = kAnyNumber);
std::optional<int> read_int(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                            const Range& range = kAnyNumber);
std::optional<bool> read_bool(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label);
std::optional<std::string> read_string(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                       const std::string& label);
/// A reference by name to a point ("arm.end", "hub"), beam or material: one word. Whether it exists is
/// checked later, against the whole model. `what` says what was expected ("a beam name").
std::optional<std::string> read_ref(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                                    const std::string& what);
extern const char* const kPointName;  // "a point name (such as 'arm.end' or 'hub')"

/// A fixed-size list of numbers; each element is checked against `range` and reported at its own place.
std::optional<Eigen::VectorXd> read_numbers(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                            const std::string& label, int size, const Range& range = kAnyNumber);
std::optional<Vec3> read_vec3(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& label,
                              const Range& range = kAnyNumber);
/// A square matrix written as a list of rows.
std::optional<Eigen::MatrixXd> read_matrix(Reader& r, const YAML::Node& n, const SourceLoc& at,
                                           const std::string& label, int size);
/// Symmetric to 1e-9 relative and positive definite; otherwise says why (prefixed by `label`).
bool check_spd(Reader& r, const SourceLoc& at, const std::string& label, const Eigen::MatrixXd& m);

// ---------------------------------------------------------------------------------------------
/// A strict view of one YAML map: reports a non-map, duplicate keys and unknown keys (with the closest
/// known one) on construction, then hands out typed values that report their own problems. Each value is
/// read as its key table says: its type, its range, whether it is always required, its default.
class MapReader {
 public:
  /// `ctx` is the map's path for messages ("beams[0] 'arm'", "" at top level). The known keys are those of
  /// `tables`, in order (several when the keys depend on a type given in the map, as the analysis's do);
  /// no tables: any key is allowed (the map of materials, keyed by name).
  MapReader(Reader& r, const YAML::Node& node, const SourceLoc& at, std::string ctx,
            std::vector<const KeyTable*> tables);
  MapReader(Reader& r, const YAML::Node& node, const SourceLoc& at, std::string ctx, const KeyTable& table)
      : MapReader(r, node, at, std::move(ctx), std::vector<const KeyTable*>{&table}) {}

  bool valid() const { return valid_; }
  const SourceLoc& loc() const { return loc_; }
  const std::string& ctx() const { return ctx_; }
  std::string prefix() const { return ctx_.empty() ? std::string() : ctx_ + ": "; }
  std::string label(const std::string& key) const { return prefix() + key; }

  /// Reads the keys that several tables share (max_iterations of either analysis) as `table` says.
  void prefer(const KeyTable& table);
  /// The key as the tables define it; a key missing from them is a programming error (std::logic_error).
  const Key& key(const std::string& name) const;
  const Range& range(const std::string& name) const { return key(name).range; }

  bool has(const std::string& key) const { return find(key) != nullptr; }
  std::vector<std::string> keys() const;
  /// The value node; only call when has(key).
  YAML::Node value(const std::string& key) const { return find(key)->value; }
  SourceLoc key_loc(const std::string& key) const { return find(key)->key_loc; }
  SourceLoc value_loc(const std::string& key) const;

  void missing(const std::string& key, const std::string& hint = "") const;
  /// Reports a missing required key; returns whether it is there.
  bool require(const std::string& key) const;
  void not_allowed(const std::string& key, const std::string& why) const;

  // Typed values, checked against the key's range; reported missing when the table marks the key required,
  // or when `required` says so (keys required only in some forms of the map).
  std::optional<double> number(const std::string& key) { return number(key, always_required(key)); }
  std::optional<double> number(const std::string& key, bool required);
  /// A number checked against `first` only: the caller checks the rest of the key's range with its own message.
  std::optional<double> number_within(const std::string& key, const Range& first);
  double number_or_default(const std::string& key);
  std::optional<int> integer(const std::string& key) { return integer(key, always_required(key)); }
  std::optional<int> integer(const std::string& key, bool required);
  std::optional<int> integer_within(const std::string& key, const Range& first);
  int integer_or_default(const std::string& key);
  std::optional<bool> boolean(const std::string& key);
  bool boolean_or_default(const std::string& key);
  std::optional<std::string> string(const std::string& key) { return string(key, always_required(key)); }
  std::optional<std::string> string(const std::string& key, bool required);
  std::optional<std::string> ref(const std::string& key, const std::string& what) {
    return ref(key, what, always_required(key));
  }
  std::optional<std::string> ref(const std::string& key, const std::string& what, bool required);
  std::optional<Vec3> vec3(const std::string& key) { return vec3(key, always_required(key)); }
  std::optional<Vec3> vec3(const std::string& key, bool required);
  Vec3 vec3_or_default(const std::string& key);
  /// One of the key's choices, with a suggestion when misspelt.
  std::optional<std::string> choice(const std::string& key) { return choice(key, always_required(key)); }
  std::optional<std::string> choice(const std::string& key, bool required);
  /// One of `valid` (the choices of several tables together).
  std::optional<std::string> choice_among(const std::string& key, const std::vector<std::string>& valid,
                                          bool required);

 private:
  struct Entry {
    std::string key;
    SourceLoc key_loc;
    YAML::Node value;  // never assigned to after construction: yaml-cpp's operator= writes through
  };
  const Entry* find(const std::string& key) const;
  bool present(const std::string& key, bool required) const;
  std::optional<std::string> string_value(const std::string& key, bool required);
  // The key's definition, which must be of `type` (a reader reading it otherwise is a programming error).
  const Key& key_of(const std::string& name, ValueType type) const;
  bool always_required(const std::string& name) const { return key(name).always_required; }

  Reader& r_;
  SourceLoc loc_;
  std::string ctx_;
  std::vector<const KeyTable*> tables_;
  bool valid_ = false;
  std::vector<Entry> entries_;
};

}  // namespace rf::model::detail
