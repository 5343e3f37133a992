// model/key_table.hpp — the keys one map of the model file accepts, each with its type, whether it is always
// required, its accepted range and its default. The reader checks every map against such a table
// (model/model_keys.hpp holds them all) and tests/schemas/model_keys_test compares each table with its
// object in schemas/model.schema.json, so the two cannot drift apart.
#pragma once
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rf::model {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// An accepted interval for a number: [lo, hi] with either end open or infinite.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  /// "> 0", ">= 1", "in (-1, 0.5)", "any number" (for messages).
  std::string str() const;
};
inline const Range kAnyNumber{};
inline const Range kPositive{0.0, kInf, true, false};
inline const Range kNonNegative{0.0, kInf, false, false};
inline const Range kAtLeastOne{1.0, kInf, false, false};

/// How the reader reads a key's value; each maps to JSON types (json_types).
enum class ValueType {
  Number,        // a number
  Integer,       // a whole number (an int)
  Boolean,       // true or false
  String,        // a string (a name, a reference, a path)
  Choice,        // one of `choices` (a string)
  List,          // a list: of numbers (each within `range`), of rows, of points or of items
  Map,           // a map: a nested object, or items keyed by name
  PointOrName,   // coordinates [x, y, z] or a point's name
  ListOrFile,    // a list of rows, or the name of a file that holds them (a study's design table)
  NumberOrMap,   // a number, or a map that stands for a history (a controller's target: a constant or a profile)
  NumberOrList,  // a number, or a list of numbers (one per component; each within `range`)
};

/// The JSON types a value of this type takes ("number", "array"...), as the schema's "type" names them.
std::vector<std::string> json_types(ValueType type);

/// What a key is set to when it is absent (nothing: absent stays absent, or the default depends on other keys).
using KeyDefault = std::variant<std::monostate, double, int, bool, std::string, std::vector<double>>;

/// One accepted key.
struct Key {
  std::string name;
  ValueType type = ValueType::Number;
  bool always_required = false;       // required in every map of this kind (the schema's "required")
  Range range;                        // numbers and integers; each number of a List
  KeyDefault fallback;                // the default
  std::vector<std::string> choices;   // Choice (and an Integer that takes only a few values, as text)

  Key required() const { Key k = *this; k.always_required = true; return k; }
  Key or_default(KeyDefault value) const { Key k = *this; k.fallback = std::move(value); return k; }
  Key one_of(std::vector<std::string> values) const { Key k = *this; k.choices = std::move(values); return k; }
};

// One key of each type: number_key("E", kPositive).required(), choice_key("type", {...}).or_default(...).
inline Key typed_key(std::string name, ValueType type, Range range = kAnyNumber) {
  Key k;
  k.name = std::move(name);
  k.type = type;
  k.range = range;
  return k;
}
inline Key number_key(std::string name, Range range = kAnyNumber) {
  return typed_key(std::move(name), ValueType::Number, range);
}
inline Key integer_key(std::string name, Range range = kAnyNumber) {
  return typed_key(std::move(name), ValueType::Integer, range);
}
inline Key boolean_key(std::string name) { return typed_key(std::move(name), ValueType::Boolean); }
inline Key string_key(std::string name) { return typed_key(std::move(name), ValueType::String); }
inline Key choice_key(std::string name, std::vector<std::string> choices) {
  return typed_key(std::move(name), ValueType::Choice).one_of(std::move(choices));
}
/// A list; `each` is the range of each of its numbers.
inline Key list_key(std::string name, Range each = kAnyNumber) {
  return typed_key(std::move(name), ValueType::List, each);
}
inline Key map_key(std::string name) { return typed_key(std::move(name), ValueType::Map); }
inline Key point_key(std::string name) { return typed_key(std::move(name), ValueType::PointOrName); }

/// The keys of one kind of map, in the order messages list them.
struct KeyTable {
  std::string schema_object;  // its object in schemas/model.schema.json, as a JSON pointer ("#/$defs/beam")
  std::vector<Key> keys;

  const Key* find(const std::string& name) const;
  std::vector<std::string> names() const;
};

}  // namespace rf::model
