// model/key_table.cpp — ranges as messages write them, and key lookup in a table.
#include "model/key_table.hpp"

#include "model/yaml_reader.hpp"

namespace rf::model {

std::string Range::str() const {
  using detail::fmt;
  const bool has_lo = lo > -kInf, has_hi = hi < kInf;
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + fmt(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + fmt(hi);
  return "any number";
}

std::vector<std::string> json_types(ValueType type) {
  switch (type) {
    case ValueType::Number: return {"number"};
    case ValueType::Integer: return {"integer"};
    case ValueType::Boolean: return {"boolean"};
    case ValueType::String:
    case ValueType::Choice: return {"string"};
    case ValueType::List: return {"array"};
    case ValueType::Map: return {"object"};
    case ValueType::NumberOrMap:
      return {"number", "object"};
    case ValueType::NumberOrList:
      return {"number", "array"};
    case ValueType::PointOrName:
    case ValueType::ListOrFile:
      return {"array", "string"};
  }
  return {};
}

const Key* KeyTable::find(const std::string& name) const {
  for (const Key& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> KeyTable::names() const {
  std::vector<std::string> out;
  for (const Key& k : keys) out.push_back(k.name);
  return out;
}

}  // namespace rf::model
