// model/write_spec.hpp — the one writer of the model file: a Spec as the YAML text read_spec reads back
// into an equal Spec (numbers written exactly, one canonical form per item, defaults left out).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "model/spec.hpp"

namespace rf::model {

struct WriteSpecOptions {
  /// Folder the text will be saved in. Relative file references (surface meshes, profile tables) are
  /// relative to the folder of `spec.file`; when base_dir is set they are rewritten relative to base_dir,
  /// so that they name the same files from there. Empty: references are written as they are.
  std::string base_dir;
  /// Comment lines at the head of the file, each written as "# line" (such as which command wrote it and
  /// from what). Empty: no header.
  std::vector<std::string> header;
  /// A comment line (or several, separated by '\n') written above a top-level section, keyed by the
  /// section's key ("beams", "joints", "supports", "surfaces", ...).
  std::map<std::string, std::string> section_comments;
};

/// The model file's text for `spec`: read_spec_from_string(write_spec(s), ...) == s, field for field
/// (SourceLocs and Spec::file aside; see first_difference in model/compare_spec.hpp), and writing that
/// again gives the same text. Layout: the top-level sections in the reader's order, beams as blocks, every
/// other item as one flow map per line, vectors as [x, y, z]; a value equal to the reader's default is left
/// out, except where it tells the reader something (positions, support types, analysis type, density).
/// Only the settings of the analysis' own type are written (the reader rejects the other type's).
/// Profile knots read from a CSV file (JointSpec::motion_file / force_file, LoadSpec::profile_file) are
/// written as that file reference, any other knots inline. Numbers use format_number (common/), so they
/// read back exactly; non-finite ones come out as .inf / .nan, which read_spec rejects at their place.
/// The spec is written as it is, not checked: write what read_spec accepts.
std::string write_spec(const Spec& spec, const WriteSpecOptions& options = {});

}  // namespace rf::model
