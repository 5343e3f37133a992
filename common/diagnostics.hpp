// common/diagnostics.hpp — user-facing problems with their place in the input, in the form compilers use.
// User-input problems go here, never to assert; programmer errors throw std::invalid_argument.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rf {

/// A place in an input file; line and column are 1-based, 0 when unknown.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col" (parts that are unknown are left out)
};

/// The place of byte `offset` of `text`, the whole content of `file`, for readers whose parser keeps none.
/// Columns count bytes, as yaml-cpp's marks do.
SourceLoc source_loc_at(const std::string& file, std::string_view text, size_t offset);

enum class Severity { Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
  std::string format() const;  // "file:12:5: error: message"
};

/// Collects every problem of a stage so the user sees all of them, not just the first.
class DiagnosticSink {
 public:
  void error(const SourceLoc& loc, std::string message);
  void warning(const SourceLoc& loc, std::string message);
  bool has_errors() const { return n_errors_ > 0; }
  int error_count() const { return n_errors_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  std::vector<Diagnostic> errors() const;
  std::string format_all() const;  // one diagnostic per line
  /// Throws InputError with every diagnostic when any error was reported.
  void throw_if_errors(const std::string& stage) const;

 private:
  std::vector<Diagnostic> diagnostics_;
  int n_errors_ = 0;
};

/// Thrown when user input is unusable; what() holds the formatted diagnostics.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Edit distance used to suggest a key or name for a misspelt one.
int edit_distance(const std::string& a, const std::string& b);
/// The closest candidate within a small edit distance, or "" when none is close enough.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rf
