// common/item_names.cpp — CAD part names made into model item names and file names.
#include "common/item_names.hpp"

#include <cctype>

namespace rf {

std::string name_characters(const std::string& text) {
  std::string s;
  for (char c : text) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return s;
}

std::string unique_item_name(const std::string& part, std::set<std::string>& used) {
  std::string s = name_characters(part);
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-') s = "part_" + s;
  if (s.size() > kMaxItemNameLength - 8) s.resize(kMaxItemNameLength - 8);  // room for a suffix "_1234567"
  std::string name = s;
  for (int k = 2; used.count(name); ++k) name = s + "_" + std::to_string(k);
  used.insert(name);
  return name;
}

}  // namespace rf
