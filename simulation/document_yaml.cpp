// simulation/document_yaml.cpp — library API, internal: a Document written for the model reader, each line's key
// path kept (simulation/document_yaml.hpp).
#include "simulation/document_yaml.hpp"

#include <cstdio>
#include <regex>

#include "common/format_number.hpp"

namespace rodforge::detail {

namespace {

// A YAML double-quoted scalar: always a string to the reader, whatever it holds ("2e11", "true", "").
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      out += esc;
    } else {
      out += c;  // other bytes as they are: the reader checks that the text is UTF-8
    }
  }
  return out + "\"";
}

// Every value on its own line, so that a line names one path: an opening bracket ends the line of its key (where
// the reader places the map or list), each value follows on its own line, and a closing bracket has a line of
// its own, named by the map or list it closes.
struct Writer {
  DocumentYaml out;
  std::string line_path;

  void newline(const std::string& next_path) {
    out.text += '\n';
    out.paths.push_back(line_path);
    line_path = next_path;
  }

  void value(const Document& d, const std::string& path, int indent) {
    switch (d.type()) {
      case Document::Type::Null:
        out.text += "null";
        return;
      case Document::Type::Boolean:
        out.text += d.boolean() ? "true" : "false";
        return;
      case Document::Type::Number:
        out.text += rf::format_number(d.number());  // shortest text read back to the same double; .nan, .inf
        return;
      case Document::Type::String:
        out.text += quoted(d.string());
        return;
      case Document::Type::List:
      case Document::Type::Map:
        break;
    }
    const bool map = d.type() == Document::Type::Map;
    const std::vector<Document>& items = d.items();
    if (items.empty()) {
      out.text += map ? "{}" : "[]";
      return;
    }
    out.text += map ? "{" : "[";
    const std::string pad(static_cast<size_t>(indent) + 2, ' ');
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string child =
          map ? (path.empty() ? "" : path + ".") + d.keys()[i] : path + "[" + std::to_string(i) + "]";
      newline(child);
      out.text += pad;
      if (map) out.text += quoted(d.keys()[i]) + ": ";
      value(items[i], child, indent + 2);
      if (i + 1 < items.size()) out.text += ',';
    }
    newline(path);
    out.text += std::string(static_cast<size_t>(indent), ' ') + (map ? "}" : "]");
  }
};

}  // namespace

DocumentYaml document_yaml(const Document& doc) {
  Writer w;
  w.value(doc, "", 0);
  w.newline("");
  return std::move(w.out);
}

std::string describe_diagnostic(const rf::Diagnostic& d, const std::string& file, const DocumentYaml& yaml) {
  if (d.loc.file != file) return d.format();
  const auto path_of_line = [&](long line) -> std::string {
    return line > 0 && static_cast<size_t>(line) <= yaml.paths.size() ? yaml.paths[static_cast<size_t>(line) - 1]
                                                                      : std::string();
  };
  const std::string path = path_of_line(d.loc.line);
  // The reader names an earlier use of a name by its line ("already used by beams[0] (line 3)").
  static const std::regex line_ref(R"(\(line (\d+)\))");
  std::string message;
  auto last = d.message.cbegin();
  for (std::sregex_iterator it(d.message.begin(), d.message.end(), line_ref), end; it != end; ++it) {
    message.append(last, (*it)[0].first);
    const std::string at = path_of_line(std::stol((*it)[1].str()));
    message += at.empty() ? (*it)[0].str() : "(at " + at + ")";
    last = (*it)[0].second;
  }
  message.append(last, d.message.cend());
  return std::string(kDocumentLabel) + (path.empty() ? "" : ": " + path) +
         (d.severity == rf::Severity::Error ? ": error: " : ": warning: ") + message;
}

}  // namespace rodforge::detail
