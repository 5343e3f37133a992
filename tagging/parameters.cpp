// tagging/parameters.cpp — `parameters:` and `${...}` substitution on the project's YAML tree.
#include "tagging/parameters.hpp"

#include <muParser.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/format_number.hpp"

namespace rf::tagging {
namespace {

SourceLoc loc_of(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return {file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

std::string number_text(double v) { return format_number(v); }

// Evaluates one expression over `values`; false with a message naming what went wrong. Parameters are
// evaluated in the file's order, each from those above it, so an unknown name may be the parameter itself, one
// defined further down, or one whose own definition failed: each gets its own message.
class Evaluator {
 public:
  explicit Evaluator(std::map<std::string, double>& values) : values_(values) {}

  std::map<std::string, int> declared;  // every name of the parameters section -> its line
  std::set<std::string> failed;         // parameters whose definition had an error
  std::string current;                  // the parameter being defined, if any

  bool eval(const std::string& expr, double& out, std::string& error) {
    if (expr.find("${") != std::string::npos) {
      error = "'${' inside '${...}' in '" + expr + "': an expression names parameters without '${'";
      return false;
    }
    try {
      mu::Parser p;
      for (auto& [name, v] : values_) p.DefineVar(name, &v);
      p.SetExpr(expr);
      out = p.Eval();
    } catch (const mu::Parser::exception_type& e) {
      if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
        error = unknown_name_message(e.GetToken());
      } else {
        error = "bad expression '" + expr + "': " + e.GetMsg();
      }
      return false;
    }
    if (!std::isfinite(out)) {
      error = "expression '" + expr + "' is not a finite number";
      return false;
    }
    return true;
  }

 private:
  std::string unknown_name_message(const std::string& token) const {
    if (!current.empty() && token == current) return "parameter '" + token + "' refers to itself";
    if (failed.count(token)) return "parameter '" + token + "' has no value: its own definition has an error";
    if (const auto d = declared.find(token); d != declared.end() && !values_.count(token))
      return "parameter '" + token + "' is defined further down (line " + std::to_string(d->second) +
             "); a parameter may use only those above it";
    std::vector<std::string> names;
    for (const auto& [name, v] : values_) names.push_back(name);
    const std::string guess = closest_match(token, names);
    if (!guess.empty()) return "unknown parameter '" + token + "' (did you mean '" + guess + "'?)";
    if (declared.empty()) return "unknown parameter '" + token + "' (the file has no parameters section)";
    return "unknown parameter '" + token + "'" + (names.empty() ? "" : " (parameters: " + join(names) + ")");
  }

  static std::string join(const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : ", ") + x;
    return s;
  }
  std::map<std::string, double>& values_;
};

// Replaces the `${...}` of one scalar; reports at the scalar.
void substitute_scalar(YAML::Node n, const std::string& file, Evaluator& ev, DiagnosticSink& sink) {
  const std::string text = n.Scalar();
  if (text.find("${") == std::string::npos) return;
  std::string out;
  size_t pos = 0;
  int n_expr = 0;
  double last = 0.0;
  bool whole = false;
  while (true) {
    const size_t open = text.find("${", pos);
    if (open == std::string::npos) {
      out += text.substr(pos);
      break;
    }
    const size_t close = text.find('}', open);
    if (close == std::string::npos) {
      sink.error(loc_of(file, n), "'" + text + "': '${' without a closing '}'");
      return;
    }
    out += text.substr(pos, open - pos);
    std::string error;
    if (!ev.eval(text.substr(open + 2, close - open - 2), last, error)) {
      sink.error(loc_of(file, n), error);
      return;
    }
    whole = open == 0 && close == text.size() - 1;
    out += number_text(last);
    ++n_expr;
    pos = close + 1;
  }
  if (n_expr == 1 && whole) {
    n = number_text(last);
    n.SetTag("?");  // a number now, even when the expression was quoted
  } else {
    n = out;
  }
}

// A project file is a few levels deep; past this the tree loops (an alias inside its own anchor, such as
// `section: &s {..., section: *s}`, makes yaml-cpp's tree cyclic) and the walk would overflow the stack.
constexpr int kMaxDepth = 64;

// False after reporting a loop; the walk then stops.
bool substitute_tree(YAML::Node n, const std::string& file, Evaluator& ev, DiagnosticSink& sink, int depth = 0) {
  if (depth > kMaxDepth) {
    sink.error(loc_of(file, n),
               "the YAML here contains itself (an alias '*name' inside the anchor '&name' it "
               "names) or nests more than " +
                   std::to_string(kMaxDepth) + " levels deep");
    return false;
  }
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      substitute_scalar(n, file, ev, sink);
      break;
    case YAML::NodeType::Sequence:
      for (size_t i = 0; i < n.size(); ++i)
        if (!substitute_tree(n[i], file, ev, sink, depth + 1)) return false;
      break;
    case YAML::NodeType::Map:
      for (auto it = n.begin(); it != n.end(); ++it)
        if (!substitute_tree(it->second, file, ev, sink, depth + 1)) return false;
      break;
    default:
      break;
  }
  return true;
}

bool is_parameter_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

std::map<std::string, double> substitute_parameters(YAML::Node& root, const std::string& file,
                                                    const std::map<std::string, double>& overrides,
                                                    DiagnosticSink& sink) {
  std::map<std::string, double> values;
  Evaluator ev(values);
  if (!root.IsMap()) return values;
  if (const YAML::Node params = root["parameters"]) {
    if (!params.IsMap()) {
      sink.error(loc_of(file, params), "parameters: expected a map of names to numbers");
    } else {
      for (auto it = params.begin(); it != params.end(); ++it)
        ev.declared.emplace(it->first.Scalar(), loc_of(file, it->first).line);
      for (auto it = params.begin(); it != params.end(); ++it) {
        const std::string name = it->first.Scalar();
        const YAML::Node v = it->second;
        if (!is_parameter_name(name) || name == "_pi" || name == "_e") {
          sink.error(loc_of(file, it->first), "parameters: '" + name + "' is not a usable parameter name (letters, "
                                                  "digits and '_', not starting with a digit)");
          continue;
        }
        if (values.count(name)) {
          sink.error(loc_of(file, it->first), "parameters: duplicate parameter '" + name + "'");
          continue;
        }
        double x = 0.0;
        std::string error;
        if (auto o = overrides.find(name); o != overrides.end()) {
          x = o->second;
        } else if (!v.IsScalar()) {
          sink.error(loc_of(file, v), "parameters: '" + name + "': expected a number or an expression");
          continue;
        } else {
          std::string text = v.Scalar();
          if (text.size() > 3 && text.rfind("${", 0) == 0 && text.back() == '}') text = text.substr(2, text.size() - 3);
          ev.current = name;
          const bool ok = ev.eval(text, x, error);
          ev.current.clear();
          if (!ok) {
            sink.error(loc_of(file, v), "parameters: '" + name + "': " + error);
            ev.failed.insert(name);
            continue;
          }
        }
        values[name] = x;
      }
    }
    root.remove("parameters");
  }
  for (const auto& [name, v] : overrides)
    if (!values.count(name)) {
      std::vector<std::string> names;
      for (const auto& [k, x] : values) names.push_back(k);
      const std::string guess = closest_match(name, names);
      sink.error(SourceLoc{file}, "--set " + name + ": the file has no parameter '" + name + "'" +
                                      (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
    }
  substitute_tree(root, file, ev, sink);
  return values;
}

}  // namespace rf::tagging
