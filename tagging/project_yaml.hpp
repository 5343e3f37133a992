// tagging/project_yaml.hpp — the project file's values as the tagging stage reads and writes them: typed
// values reported at their line and column, and numbers written so that they read back bit for bit.
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/types.hpp"

namespace rf::tagging {

/// Reads values of one project file; every problem goes to the sink at the node's place.
class ProjectYaml {
 public:
  ProjectYaml(std::string file, DiagnosticSink& sink) : file_(std::move(file)), sink_(sink) {}
  SourceLoc loc(const YAML::Node& n) const;
  void error(const YAML::Node& at, const std::string& msg);
  void warning(const YAML::Node& at, const std::string& msg);
  /// Whether `n` is a map whose keys are all in `known`; an unknown key is reported with the closest valid one.
  bool check_keys(const YAML::Node& n, const std::string& ctx, const std::vector<std::string>& known);
  std::optional<double> number(const YAML::Node& n, const std::string& label);
  std::optional<Vec3> vec3(const YAML::Node& n, const std::string& label);
  const std::string& file() const { return file_; }
  DiagnosticSink& sink() { return sink_; }

 private:
  std::string file_;
  DiagnosticSink& sink_;
};

/// A number as text that reads back to the same double (%.17g).
std::string exact_number(double x);
/// A generated node (no YAML mark): a 3-vector in flow style, numbers as exact_number writes them.
YAML::Node vec_node(const Vec3& v);
/// For messages: "(x, y, z)" and numbers to 4 digits; a list of names, cut after `limit`.
std::string fmt_vec(const Vec3& v);
std::string short_number(double x);
std::string join_names(const std::vector<std::string>& names, size_t limit = 12);

}  // namespace rf::tagging
