// common/csv_row.hpp — the fields of one line of a CSV table, for every reader of the tables rodforge writes
// (tables/*.csv, results.csv) and of those users give it (a study's designs, a profile's knots).
#pragma once
#include <string>
#include <vector>

namespace rf {

/// Splits `line` at its commas as RFC 4180 reads it: every field counted (an empty last one too), a field in
/// double quotes taken without them ("" in it is one quote, a comma in it is text), a CR at the end of the line
/// dropped. A line holds one row: a quoted field does not continue on the next line.
std::vector<std::string> split_csv_row(const std::string& line);

}  // namespace rf
