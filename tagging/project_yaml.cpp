// tagging/project_yaml.cpp — typed values of project items with their places, and exact number writing.
#include "tagging/project_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/format_number.hpp"

namespace rf::tagging {

std::string exact_number(double x) { return format_number(x); }
YAML::Node vec_node(const Vec3& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(exact_number(v(i)));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

std::string fmt_vec(const Vec3& v) {
  return "(" + format_significant(v.x(), 6) + ", " + format_significant(v.y(), 6) + ", " + format_significant(v.z(), 6) + ")";
}

std::string join_names(const std::vector<std::string>& w, size_t limit) {
  std::string s;
  for (size_t i = 0; i < w.size() && i < limit; ++i) s += (i ? ", " : "") + w[i];
  if (w.size() > limit) s += ", ... (" + std::to_string(w.size()) + " in all)";
  return s;
}

std::string short_number(double x) { return format_significant(x, 4); }

SourceLoc ProjectYaml::loc(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  return {file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}
void ProjectYaml::error(const YAML::Node& at, const std::string& msg) { sink_.error(loc(at), msg); }
void ProjectYaml::warning(const YAML::Node& at, const std::string& msg) { sink_.warning(loc(at), msg); }

bool ProjectYaml::check_keys(const YAML::Node& n, const std::string& ctx, const std::vector<std::string>& known) {
  if (!n.IsMap()) {
    error(n, ctx + ": expected a map");
    return false;
  }
  bool ok = true;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    const std::string guess = closest_match(k, known);
    error(it->first, ctx + ": unknown key '" + k + "'" +
                         (guess.empty() ? " (valid keys: " + join_names(known) + ")" : " (did you mean '" + guess + "'?)"));
    ok = false;
  }
  return ok;
}

std::optional<double> ProjectYaml::number(const YAML::Node& n, const std::string& label) {
  if (n.IsScalar()) {
    try {
      size_t used = 0;
      const double v = std::stod(n.Scalar(), &used);
      if (used == n.Scalar().size() && std::isfinite(v)) return v;
    } catch (...) {
    }
  }
  error(n, label + ": expected a finite number");
  return std::nullopt;
}
std::optional<Vec3> ProjectYaml::vec3(const YAML::Node& n, const std::string& label) {
  if (!n.IsSequence() || n.size() != 3) {
    error(n, label + ": expected a list of 3 numbers");
    return std::nullopt;
  }
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const auto x = number(n[i], label);
    if (!x) return std::nullopt;
    v(i) = *x;
  }
  return v;
}

}  // namespace rf::tagging
