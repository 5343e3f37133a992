// common/utf8.hpp — the one text-encoding rule, applied where input enters:
//  - text files a user writes (model, project, URDF, profile tables) and command-line values must be UTF-8; the
//    readers refuse anything else at its file:line:col (utf8_problem gives the words);
//  - names taken from CAD files (STL solid names, scene node names, STEP product names, file stems) are made
//    valid UTF-8 (to_valid_utf8), since many CAD tools still write Windows-1252 and the user cannot edit them.
// Everything written (YAML, JSON, SVG, HTML, VTK) is then UTF-8.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace rf {

/// Offset of the first byte that does not begin a well-formed UTF-8 sequence (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF), or nullopt when `text` is valid UTF-8.
std::optional<size_t> first_invalid_utf8(std::string_view text);

/// Why the byte at `offset` (from first_invalid_utf8) is no UTF-8, in words for a message: "the byte 0xE9 is not
/// UTF-8 (text saved as Latin-1 or Windows-1252?)".
std::string utf8_problem(std::string_view text, size_t offset);

/// `text` with its valid UTF-8 sequences kept and every other byte read as Windows-1252 (a superset of Latin-1's
/// printable range), so that "Caf\xE9" becomes "Café"; bytes that code page leaves undefined become U+FFFD.
std::string to_valid_utf8(std::string_view text);

}  // namespace rf
