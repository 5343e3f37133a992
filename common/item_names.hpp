// common/item_names.hpp — CAD part names made into model item names and file names.
#pragma once
#include <set>
#include <string>

namespace rf {

/// `text` with every character but letters, digits, '_' and '-' replaced by '_' (safe in YAML keys and paths).
std::string name_characters(const std::string& text);

/// A part name as a model item name: name_characters, not starting with a digit or '-', made unique among
/// `used` by a suffix _2, _3, ...; the result is added to `used`.
std::string unique_item_name(const std::string& part, std::set<std::string>& used);

}  // namespace rf
