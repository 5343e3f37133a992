// include/rodforge/document.hpp — library API: a model or project file built in code, as the tree its YAML is (maps
// with keys in order, lists, numbers, booleans, strings), for Simulation (docs/library.md).
#pragma once
#include <cstddef>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rodforge {

/// One value of a model file: null (the default), a boolean, a number, a string, a list or a map whose keys keep
/// the order they were added in, as a file's do. Integers are numbers: the reader takes an integral number where
/// a file's key wants an integer.
///
///   rodforge::Document doc;
///   doc["beams"][0]["name"] = "arm";
///   doc["beams"][0]["start"] = {0, 0, 0};  // braces: a list
///   doc["analysis"] = rodforge::Document::map({{"type", "dynamic"}, {"duration", 1.0}});
///
/// doc[key] makes a null value a map and adds the key when missing; doc[i] makes a null value a list and grows it
/// to i + 1 values (nulls). Asking a value for what it is not (a key of a list, the number of a string) throws
/// std::invalid_argument. Braces make a list, except around a single Document, which C++ may take as that Document
/// (`doc["joints"] = {joint}` assigns the joint itself): a list of one Document is Document::list({joint}). The
/// values are held in std::vectors: adding to a map or list may move the values a reference from it points to.
class Document {
 public:
  enum class Type { Null, Boolean, Number, String, List, Map };

  Document() = default;
  Document(std::nullptr_t) {}
  Document(bool b) : type_(Type::Boolean), boolean_(b) {}
  template <class T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Document(T number) : type_(Type::Number), number_(static_cast<double>(number)) {}
  Document(const char* s) : type_(Type::String), string_(s) {}
  Document(std::string s) : type_(Type::String), string_(std::move(s)) {}
  Document(std::initializer_list<Document> items) : type_(Type::List), items_(items) {}

  static Document list(std::vector<Document> items = {});
  /// Keys in the order given; a repeated key is kept twice, as in a file, and the reader reports it.
  static Document map(std::initializer_list<std::pair<std::string, Document>> entries = {});

  Type type() const { return type_; }
  bool boolean() const;
  double number() const;
  const std::string& string() const;
  /// A list's values, or a map's values in the order of keys().
  const std::vector<Document>& items() const;
  const std::vector<std::string>& keys() const;  // a map's
  std::size_t size() const;                      // a list's values or a map's keys; 0 otherwise

  Document& operator[](const std::string& key);
  Document& operator[](std::size_t index);
  /// The value of a key (the first, if repeated) or index; throws std::invalid_argument when there is none.
  const Document& at(const std::string& key) const;
  const Document& at(std::size_t index) const;
  bool contains(const std::string& key) const;
  /// Appends to a list (a null value becomes one).
  void push_back(Document value);

  friend bool operator==(const Document& a, const Document& b);
  friend bool operator!=(const Document& a, const Document& b) { return !(a == b); }

 private:
  Type type_ = Type::Null;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<std::string> keys_;  // a map's, one per value in items_
  std::vector<Document> items_;
};

}  // namespace rodforge
