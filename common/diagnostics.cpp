// common/diagnostics.cpp — formatting and collection of user-facing diagnostics.
#include "common/diagnostics.hpp"

#include <algorithm>
#include <sstream>

namespace rf {

std::string SourceLoc::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

SourceLoc source_loc_at(const std::string& file, std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  const size_t line_start = before.rfind('\n');
  const int column = static_cast<int>(offset - (line_start == std::string_view::npos ? 0 : line_start + 1)) + 1;
  return {file, line, column};
}

std::string Diagnostic::format() const {
  return loc.str() + (severity == Severity::Error ? ": error: " : ": warning: ") + message;
}

void DiagnosticSink::error(const SourceLoc& loc, std::string message) {
  diagnostics_.push_back({Severity::Error, loc, std::move(message)});
  ++n_errors_;
}

void DiagnosticSink::warning(const SourceLoc& loc, std::string message) {
  diagnostics_.push_back({Severity::Warning, loc, std::move(message)});
}

std::vector<Diagnostic> DiagnosticSink::errors() const {
  std::vector<Diagnostic> out;
  for (const auto& d : diagnostics_)
    if (d.severity == Severity::Error) out.push_back(d);
  return out;
}

std::string DiagnosticSink::format_all() const {
  std::ostringstream os;
  for (const auto& d : diagnostics_) os << d.format() << "\n";
  return os.str();
}

void DiagnosticSink::throw_if_errors(const std::string& stage) const {
  if (!has_errors()) return;
  std::ostringstream os;
  for (const auto& d : diagnostics_) os << d.format() << "\n";
  os << n_errors_ << (n_errors_ == 1 ? " error" : " errors") << " in " << stage;
  throw InputError(os.str());
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  const int limit = std::max<int>(2, static_cast<int>(word.size()) / 3);
  return best_d <= limit ? best : std::string();
}

}  // namespace rf
