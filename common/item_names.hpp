// common/item_names.hpp — CAD part names made into model item names and file names.
#pragma once
#include <cstddef>
#include <set>
#include <string>

namespace rf {

/// The longest name of a beam, rigid body or surface, in bytes. Names become parts of file names (plots, surface
/// meshes), which most file systems limit to 255 bytes; this leaves room for the prefixes and suffixes added.
inline constexpr size_t kMaxItemNameLength = 128;

/// `text` with every character but letters, digits, '_' and '-' replaced by '_' (safe in YAML keys and paths).
std::string name_characters(const std::string& text);

/// A part name as a model item name: name_characters, not starting with a digit or '-', made unique among
/// `used` by a suffix _2, _3, ...; cut to fit kMaxItemNameLength (a CAD node path can be longer); the result is
/// added to `used`.
std::string unique_item_name(const std::string& part, std::set<std::string>& used);

}  // namespace rf
