// model/number_at_path.cpp — the path walk of model/number_at_path.hpp.
#include "model/number_at_path.hpp"

#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/format_number.hpp"
#include "model/yaml_reader.hpp"

namespace rf::model {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> segments;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return segments;
    start = dot + 1;
  }
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

/// The name to suggest for `word`: one that it begins (damp: damping), else the closest.
std::string suggestion(const std::string& word, const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if (n.size() > word.size() && n.compare(0, word.size(), word) == 0) return n;
  return closest_match(word, names);
}

std::string item_name(const YAML::Node& item) {
  if (!item.IsMap()) return "";
  const YAML::Node name = item["name"];
  return name && name.IsScalar() ? name.Scalar() : "";
}

/// The node `path` leads to (kept in `target`), or the problem. Walks with const access: a non-const
/// operator[] of yaml-cpp would add every key it is asked for.
std::string walk(const YAML::Node& root, const std::string& path, YAML::Node& target) {
  if (path.empty()) return "an empty path; expected keys separated by '.', such as joints.shoulder.stiffness";
  const std::vector<std::string> segments = split_path(path);
  YAML::Node node(root);  // moved down by reset(): assigning a yaml-cpp node would overwrite what it refers to
  std::string walked;
  for (const std::string& seg : segments) {
    const std::string here = walked.empty() ? "the file" : "'" + walked + "'";
    if (seg.empty()) return "an empty segment in '" + path + "' (two dots, or a dot at an end)";
    YAML::Node next;
    if (node.IsMap()) {
      const YAML::Node& map = node;
      if (map[seg]) {
        next.reset(map[seg]);
      } else {
        std::vector<std::string> keys;
        for (const auto& kv : map) keys.push_back(kv.first.Scalar());
        const std::string guess = suggestion(seg, keys);
        return here + " has no '" + seg + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
               "; it has: " + detail::join(keys) +
               " (a path changes a value the file gives; add it to the file first to vary it)";
      }
    } else if (node.IsSequence()) {
      const YAML::Node& list = node;
      std::vector<std::string> names;
      bool found = false;  // (a default yaml-cpp node counts as defined: it cannot say "not found")
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string name = item_name(list[i]);
        if (!name.empty()) names.push_back(name);
        if (!found && !name.empty() && name == seg) next.reset(list[i]), found = true;
      }
      if (!found && is_index(seg) && std::stoul(seg) < list.size()) next.reset(list[std::stoul(seg)]), found = true;
      if (!found) {
        const std::string guess = suggestion(seg, names);
        return here + " has no item '" + seg + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
               "; its items: " + (names.empty() ? "" : detail::join(names) + ", or ") + "an index from 0 to " +
               std::to_string(static_cast<long>(list.size()) - 1);
      }
    } else {
      return "'" + walked + "' is " + detail::describe(node) + ", which has no '" + seg + "'";
    }
    walked += (walked.empty() ? "" : ".") + seg;
    node.reset(next);
  }
  double value = 0.0;
  if (!node.IsScalar() || detail::is_explicit_string(node) ||
      detail::parse_number(node.Scalar(), value) == detail::NumberKind::NotNumber)
    return "'" + path + "' is " + detail::describe(node) + ", not a number";
  target.reset(node);
  return "";
}

}  // namespace

std::string number_path_problem(const YAML::Node& root, const std::string& path) {
  YAML::Node target;
  return walk(root, path, target);
}

std::string set_number_at_path(YAML::Node& root, const std::string& path, double value) {
  YAML::Node target;
  const std::string problem = walk(root, path, target);
  if (problem.empty()) target = format_number(value);  // assigns the scalar in place: the mark stays
  return problem;
}

}  // namespace rf::model
