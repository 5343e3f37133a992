// common/csv_row.cpp — see common/csv_row.hpp.
#include "common/csv_row.hpp"

namespace rf {

std::vector<std::string> split_csv_row(const std::string& line) {
  const size_t end = !line.empty() && line.back() == '\r' ? line.size() - 1 : line.size();
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < end; ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"')
        fields.back() += c;
      else if (i + 1 < end && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else
        quoted = false;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '"' && fields.back().empty()) {
      quoted = true;
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace rf
