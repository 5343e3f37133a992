// model/read_spec.cpp — the model file (YAML) read strictly into a Spec: the document, its top-level sections
// and the names shared across them. Every key is checked against its key table (model/model_keys.hpp, which
// tests/schemas/model_keys_test holds to schemas/model.schema.json), every value against its type and
// physical range, and every problem goes to the DiagnosticSink with file:line:col, the item's path and name,
// and a suggestion for a misspelt key. The items are read by model/read_*.cpp. Nothing is resolved here:
// cross-references between items are compile_model's job.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/item_names.hpp"
#include "common/regular_file.hpp"
#include "common/utf8.hpp"
#include "model/model_keys.hpp"
#include "model/read_items.hpp"
#include "model/read_spec_yaml.hpp"
#include "model/spec.hpp"

namespace rf::model {

namespace detail {

std::string item_ctx(const std::string& list, size_t index, const YAML::Node& n) {
  std::string ctx = list + "[" + std::to_string(index) + "]";
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == "name" && it->second.IsScalar()) {
        const std::string& name = it->second.Scalar();  // a long one is named by its start
        return ctx + " '" + (name.size() > 40 ? name.substr(0, 40) + "..." : name) + "'";
      }
  return ctx;
}

// `name:` of a beam or rigid body: required, an identifier without '.', unique across both lists.
std::string read_name(Reader& r, MapReader& m, const std::string& item, NameTable& names) {
  const auto name = m.string("name");
  if (!name) return {};
  const SourceLoc at = m.value_loc("name");
  const std::string& s = *name;
  auto is_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  auto is_rest = [&](char c) { return is_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-'; };
  if (s.find('.') != std::string::npos) {
    r.error(at, m.prefix() + "name '" + s +
                    "' must not contain '.' (it separates an item from its point, as in 'arm.end')");
  } else if (s.empty() || !is_start(s[0]) || !std::all_of(s.begin(), s.end(), is_rest)) {
    r.error(at, m.prefix() + "name '" + s +
                    "' is not a valid name (letters, digits, '_' and '-', starting with a letter or '_')");
  } else if (s.size() > kMaxItemNameLength) {
    r.error(at, m.prefix() + "name '" + s.substr(0, 40) + "...' is " + std::to_string(s.size()) +
                    " characters long; names are at most " + std::to_string(kMaxItemNameLength) +
                    " (they become parts of file names)");
  } else if (const auto it = names.uses.find(s); it != names.uses.end()) {
    r.error(at, m.prefix() + "duplicate name '" + s + "': already used by " + it->second.item + " (line " +
                    std::to_string(it->second.at.line) + "); beams and rigid bodies share one set of names");
  } else {
    names.uses[s] = {item, at};
  }
  return s;
}

}  // namespace detail

using namespace detail;

namespace {

// Calls `item(node, index, loc)` for each element of the list under `key`.
template <class F>
void for_each_item(Reader& r, MapReader& top, const std::string& key, F item) {
  if (!top.has(key)) return;
  const YAML::Node list = top.value(key);
  const SourceLoc at = top.value_loc(key);
  if (!list.IsSequence()) {
    r.error(at, key + ": expected a list, got " + describe(list));
    return;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    item(e, i, r.value_loc(e, at));
  }
}

void read_model(Reader& r, const YAML::Node& root, Spec& spec) {
  const SourceLoc at = r.value_loc(root, SourceLoc{r.file, 1, 1});
  if (!root.IsMap()) {
    r.error(at, "expected the model as a map of sections (title, materials, beams, rigid_bodies, supports, loads, "
                "analysis, outputs), got " + describe(root));
    return;
  }
  MapReader top(r, root, at, "", kModelKeys);
  if (const auto t = top.string("title")) spec.title = *t;
  if (top.has("materials")) read_materials(r, top.value("materials"), top.value_loc("materials"), spec);

  NameTable names;
  for_each_item(r, top, "beams", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.beams.push_back(read_beam(r, n, loc, "beams[" + std::to_string(i) + "]", item_ctx("beams", i, n), names));
  });
  for_each_item(r, top, "rigid_bodies", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.bodies.push_back(read_body(r, n, loc, "rigid_bodies[" + std::to_string(i) + "]",
                                    item_ctx("rigid_bodies", i, n), names));
  });
  std::vector<std::string> joint_names;
  for_each_item(r, top, "joints", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.joints.push_back(read_joint(r, n, loc, "joints[" + std::to_string(i) + "]", joint_names));
  });
  for_each_item(r, top, "supports", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.supports.push_back(read_support(r, n, loc, "supports[" + std::to_string(i) + "]"));
  });
  for_each_item(r, top, "loads", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.loads.push_back(read_load(r, n, loc, "loads[" + std::to_string(i) + "]"));
  });
  if (top.has("analysis")) read_analysis(r, top.value("analysis"), top.value_loc("analysis"), spec.analysis);
  if (top.has("outputs")) read_outputs(r, top.value("outputs"), top.value_loc("outputs"), spec.outputs);
  for_each_item(r, top, "surfaces", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.surfaces.push_back(read_surface(r, n, loc, item_ctx("surfaces", i, n)));
  });
  check_surface_targets(r, spec);
  std::vector<std::string> controller_names;
  for_each_item(r, top, "controllers", [&](const YAML::Node& n, size_t i, const SourceLoc& loc) {
    spec.controllers.push_back(read_controller(r, n, loc, item_ctx("controllers", i, n), controller_names));
  });

  // Material names are the one cross-reference checked here: they live in this file's own table.
  std::vector<std::string> known;
  for (const auto& [name, mat] : spec.materials) known.push_back(name);
  for (size_t i = 0; i < spec.beams.size(); ++i) {
    const SectionSpec& sec = spec.beams[i].section;
    if (sec.material.empty() || spec.materials.count(sec.material)) continue;
    const std::string guess = closest_match(sec.material, known);
    std::string ctx = "beams[" + std::to_string(i) + "]";
    if (!spec.beams[i].name.empty()) ctx += " '" + spec.beams[i].name + "'";
    r.error(sec.material_src, ctx + ": section: unknown material '" + sec.material + "'" +
                                  (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                                  (known.empty() ? "; no materials are defined" : "; known: " + join(known)));
  }
}

/// Records where each document starts, and nothing else. yaml-cpp 0.7's YAML::LoadAll loops forever,
/// allocating until the process is killed, on a token the parser cannot place (a stray ',' at block level;
/// jbeder/yaml-cpp#1040, fixed upstream by #1319): it keeps reporting empty documents at the same place.
/// Driving the parser ourselves with this probe lets us see that and stop.
struct DocumentProbe : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace


std::optional<YAML::Node> parse_yaml_document(const std::string& yaml, const std::string& name, DiagnosticSink& sink,
                                              const std::string& what) {
  Reader r{name, sink};
  const std::string empty = "the " + what + " is empty; expected a map of sections (title, materials, beams, "
                            "rigid_bodies, supports, loads, analysis, outputs)";
  // A NUL byte means binary data (a binary STL given as a model, say): say so, rather than echo the bytes in
  // a syntax error.
  if (const size_t nul = yaml.find('\0'); nul != std::string::npos) {
    r.error(source_loc_at(name, yaml, nul),
            "not a text file: a NUL byte here (binary data, such as a binary STL); a " + what + " is YAML text");
    return std::nullopt;
  }
  // One encoding for every text we read and write (common/utf8.hpp): a Latin-1 title would otherwise pass here
  // and break the JSON and SVG written after the solve.
  if (const std::optional<size_t> bad = first_invalid_utf8(yaml)) {
    r.error(source_loc_at(name, yaml, *bad),
            "not UTF-8 text: " + utf8_problem(yaml, *bad) + "; save the " + what + " as UTF-8");
    return std::nullopt;
  }
  YAML::Node root;
  try {
    // Syntax first, over every document, without building nodes (see DocumentProbe for why).
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    DocumentProbe probe;
    while (probe.starts.size() < 1000 && parser.HandleNextDocument(probe)) {
      const size_t n = probe.starts.size();
      if (n >= 2 && probe.starts[n - 1].pos == probe.starts[n - 2].pos) {  // no progress: a token it cannot place
        const YAML::Mark& at = probe.starts[n - 1];
        const std::string token = at.pos >= 0 && static_cast<size_t>(at.pos) < yaml.size()
                                      ? std::string(1, yaml[static_cast<size_t>(at.pos)]) : std::string();
        r.error(r.loc(at), "YAML syntax error: unexpected '" + token + "'");
        return std::nullopt;
      }
    }
    if (probe.starts.empty()) {
      r.error(SourceLoc{name}, empty);
      return std::nullopt;
    }
    if (probe.starts.size() > 1)
      r.error(r.loc(probe.starts[1]), "the file holds " + std::to_string(probe.starts.size()) +
                                          " YAML documents; a " + what + " holds exactly one");
    root = YAML::Load(yaml);  // the first document only
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp says "bad file" for this
    r.error(r.loc(e.mark), "the YAML is nested too deeply here (yaml-cpp stops at depth " + std::to_string(e.depth()) +
                               "); a " + what + " is a few levels deep");
    return std::nullopt;
  } catch (const YAML::Exception& e) {  // ParserException and its kin carry the place of the problem
    r.error(r.loc(e.mark), "YAML syntax error: " + e.msg);
    return std::nullopt;
  } catch (const std::exception& e) {
    r.error(SourceLoc{name}, std::string("cannot parse the file: ") + e.what());
    return std::nullopt;
  }
  if (root.IsNull()) {
    r.error(SourceLoc{name, 1, 1}, empty);
    return std::nullopt;
  }
  return root;
}

Spec read_spec_from_node(const YAML::Node& root, const std::string& name, DiagnosticSink& sink) {
  Spec spec;
  spec.file = name;
  Reader r{name, sink};
  try {
    read_model(r, root, spec);
  } catch (const std::exception& e) {  // a yaml-cpp surprise must not escape as a crash
    r.error(SourceLoc{name}, std::string("internal error while reading the model: ") + e.what());
  }
  return spec;
}

Spec read_spec_from_string(const std::string& yaml, const std::string& name, DiagnosticSink& sink) {
  const std::optional<YAML::Node> root = parse_yaml_document(yaml, name, sink, "model file");
  if (!root) {
    Spec spec;
    spec.file = name;
    return spec;
  }
  return read_spec_from_node(*root, name, sink);
}

Spec read_spec(const std::string& path, DiagnosticSink& sink) {
  const std::string problem = regular_file_problem(path);
  std::ifstream in;
  if (problem.empty()) in.open(path, std::ios::binary);
  if (!problem.empty() || !in) {
    Spec spec;
    spec.file = path;
    sink.error(SourceLoc{path}, "cannot open model file '" + path +
                                    "': " + (problem.empty() ? "permission denied or unreadable" : problem));
    return spec;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    Spec spec;
    spec.file = path;
    sink.error(SourceLoc{path}, "cannot read model file '" + path + "'");
    return spec;
  }
  return read_spec_from_string(text.str(), path, sink);
}

}  // namespace rf::model

