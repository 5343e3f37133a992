// simulation/document.cpp — library API: the tree of a model file built in code (include/rodforge/document.hpp).
#include "rodforge/document.hpp"

#include <algorithm>
#include <stdexcept>

namespace rodforge {

namespace {

const char* type_name(Document::Type t) {
  switch (t) {
    case Document::Type::Null:
      return "null";
    case Document::Type::Boolean:
      return "a boolean";
    case Document::Type::Number:
      return "a number";
    case Document::Type::String:
      return "a string";
    case Document::Type::List:
      return "a list";
    case Document::Type::Map:
      return "a map";
  }
  return "a value";
}

// `what` asked of a value that must be of type `t`.
void expect(const Document& d, Document::Type t, const std::string& what) {
  if (d.type() != t)
    throw std::invalid_argument("Document: " + what + " on " + type_name(d.type()) + " (expected " + type_name(t) +
                                ")");
}

}  // namespace

Document Document::list(std::vector<Document> items) {
  Document d;
  d.type_ = Type::List;
  d.items_ = std::move(items);
  return d;
}

Document Document::map(std::initializer_list<std::pair<std::string, Document>> entries) {
  Document d;
  d.type_ = Type::Map;
  for (const auto& [key, value] : entries) {
    d.keys_.push_back(key);
    d.items_.push_back(value);
  }
  return d;
}

bool Document::boolean() const {
  expect(*this, Type::Boolean, "the boolean");
  return boolean_;
}

double Document::number() const {
  expect(*this, Type::Number, "the number");
  return number_;
}

const std::string& Document::string() const {
  expect(*this, Type::String, "the string");
  return string_;
}

const std::vector<Document>& Document::items() const {
  if (type_ != Type::Map) expect(*this, Type::List, "the items");
  return items_;
}

const std::vector<std::string>& Document::keys() const {
  expect(*this, Type::Map, "the keys");
  return keys_;
}

std::size_t Document::size() const { return type_ == Type::List || type_ == Type::Map ? items_.size() : 0; }

Document& Document::operator[](const std::string& key) {
  if (type_ == Type::Null) type_ = Type::Map;
  expect(*this, Type::Map, "key '" + key + "'");
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (it != keys_.end()) return items_[static_cast<std::size_t>(it - keys_.begin())];
  keys_.push_back(key);
  items_.emplace_back();
  return items_.back();
}

Document& Document::operator[](std::size_t index) {
  if (type_ == Type::Null) type_ = Type::List;
  expect(*this, Type::List, "index " + std::to_string(index));
  if (index >= items_.size()) items_.resize(index + 1);
  return items_[index];
}

const Document& Document::at(const std::string& key) const {
  expect(*this, Type::Map, "key '" + key + "'");
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (it == keys_.end()) throw std::invalid_argument("Document: no key '" + key + "'");
  return items_[static_cast<std::size_t>(it - keys_.begin())];
}

const Document& Document::at(std::size_t index) const {
  expect(*this, Type::List, "index " + std::to_string(index));
  if (index >= items_.size())
    throw std::invalid_argument("Document: index " + std::to_string(index) + " of a list of " +
                                std::to_string(items_.size()));
  return items_[index];
}

bool Document::contains(const std::string& key) const {
  return type_ == Type::Map && std::find(keys_.begin(), keys_.end(), key) != keys_.end();
}

void Document::push_back(Document value) {
  if (type_ == Type::Null) type_ = Type::List;
  expect(*this, Type::List, "push_back");
  items_.push_back(std::move(value));
}

bool operator==(const Document& a, const Document& b) {
  if (a.type_ != b.type_) return false;
  switch (a.type_) {
    case Document::Type::Null:
      return true;
    case Document::Type::Boolean:
      return a.boolean_ == b.boolean_;
    case Document::Type::Number:
      return a.number_ == b.number_;
    case Document::Type::String:
      return a.string_ == b.string_;
    case Document::Type::List:
    case Document::Type::Map:
      return a.keys_ == b.keys_ && a.items_ == b.items_;
  }
  return false;
}

}  // namespace rodforge
