// model/read_sections.cpp — materials, and a beam's section: explicit stiffness (six diagonal terms or a 6x6
// matrix, with mass terms) or a material and a closed-form shape.
#include <algorithm>
#include <map>

#include "model/model_keys.hpp"
#include "model/read_items.hpp"

namespace rf::model::detail {

void read_materials(Reader& r, const YAML::Node& n, const SourceLoc& at, Spec& spec) {
  MapReader all(r, n, at, "materials", std::vector<const KeyTable*>{});
  if (!all.valid()) return;
  for (const auto& name : all.keys()) {
    MaterialSpec mat;
    mat.name = name;
    mat.src = all.value_loc(name);
    if (!is_name_text(name))
      r.error(all.key_loc(name), "materials: '" + name + "' is not a material name: names are non-empty and "
                                 "contain no spaces");
    MapReader m(r, all.value(name), mat.src, "materials '" + name + "'", kMaterialKeys);
    if (!m.valid()) {
      spec.materials[name] = mat;  // known, though unusable: no "unknown material" on top of this error
      continue;
    }
    mat.E = m.number("E").value_or(0.0);
    mat.nu = m.number("nu");
    mat.G = m.number("G");
    if (!m.has("nu") && !m.has("G"))
      r.error(m.loc(), m.prefix() + "missing required key 'nu' or 'G' (give at least one)");
    mat.density = m.number_or_default("density");
    spec.materials[name] = mat;
  }
}

ShapeSpec read_shape(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  ShapeSpec shape;
  shape.src = at;
  MapReader m(r, n, at, ctx + ": shape", kShapeKeys);
  if (!m.valid()) return shape;
  const auto type = m.choice("type");
  if (!type) return shape;
  // Each type takes its own dimensions; a dimension of another type is most likely a wrong `type`.
  const std::map<std::string, std::vector<std::string>> dims = {
      {"circle", {"radius"}}, {"tube", {"outer_radius", "inner_radius"}}, {"rectangle", {"width", "height"}}};
  const auto& mine = dims.at(*type);
  for (const auto& key : m.keys())
    if (key != "type" && std::find(mine.begin(), mine.end(), key) == mine.end())
      m.not_allowed(key, "for a " + *type + " shape (it takes " + quoted_list(mine) + ")");
  if (*type == "circle") {
    shape.kind = ShapeSpec::Kind::Circle;
    shape.radius = m.number("radius", true).value_or(0.0);
  } else if (*type == "tube") {
    shape.kind = ShapeSpec::Kind::Tube;
    const auto outer = m.number("outer_radius", true);
    const auto inner = m.number("inner_radius", true);
    if (outer && inner && !(*outer > *inner))
      r.error(m.value_loc("inner_radius"), m.prefix() + "inner_radius (" + m.value("inner_radius").Scalar() +
                                               ") must be smaller than outer_radius (" +
                                               m.value("outer_radius").Scalar() + ")");
    shape.outer_radius = outer.value_or(0.0);
    shape.inner_radius = inner.value_or(0.0);
  } else {
    shape.kind = ShapeSpec::Kind::Rectangle;
    shape.width = m.number("width", true).value_or(0.0);
    shape.height = m.number("height", true).value_or(0.0);
  }
  return shape;
}

SectionSpec read_section(Reader& r, const YAML::Node& n, const SourceLoc& at, const std::string& ctx) {
  static const std::vector<std::string> kDiag = {"EA", "GA2", "GA3", "GJ", "EI2", "EI3"};
  SectionSpec sec;
  sec.src = at;
  MapReader m(r, n, at, ctx + ": section", kSectionKeys);
  if (!m.valid()) return sec;

  // Which form: explicit (six diagonal terms, or a full matrix) or material + shape.
  std::vector<std::string> diag_given, diag_missing;
  for (const auto& k : kDiag) (m.has(k) ? diag_given : diag_missing).push_back(k);
  const bool has_matrix = m.has("stiffness");
  const bool explicit_form = !diag_given.empty() || has_matrix;
  const bool material_form = m.has("material") || m.has("shape");

  if (explicit_form && material_form) {
    const std::string key = m.has("material") ? "material" : "shape";
    r.error(m.key_loc(key), m.prefix() + "explicit stiffness (" +
                                quoted_list(has_matrix ? std::vector<std::string>{"stiffness"} : diag_given) +
                                ") and the material form ('material' + 'shape') are mutually exclusive");
  } else if (!explicit_form && !material_form) {
    r.error(m.loc(), m.prefix() + "missing stiffness: give 'material' + 'shape', or all of " + quoted_list(kDiag) +
                         ", or a 6x6 'stiffness' matrix");
  }
  if (!diag_given.empty() && has_matrix)
    r.error(m.key_loc("stiffness"), m.prefix() + "give either " + quoted_list(kDiag) +
                                        " or a full 'stiffness' matrix, not both");
  else if (!diag_given.empty() && !diag_missing.empty())
    r.error(m.loc(), m.prefix() + "explicit stiffness needs all of " + join(kDiag) + "; missing " + join(diag_missing));

  // Explicit values (read whenever present, so that every bad value is reported).
  Vec6 diag = Vec6::Zero();
  bool diag_ok = diag_missing.empty();
  for (size_t i = 0; i < kDiag.size(); ++i) {
    const auto v = m.number(kDiag[i]);
    if (v) diag[static_cast<int>(i)] = *v;
    else diag_ok = false;
  }
  if (diag_ok && !has_matrix) sec.stiffness = Mat6(diag.asDiagonal());
  if (has_matrix) {
    const auto k = read_matrix(r, m.value("stiffness"), m.value_loc("stiffness"), m.label("stiffness"), 6);
    if (k && check_spd(r, m.value_loc("stiffness"), m.label("stiffness"), *k) && diag_given.empty())
      sec.stiffness = Mat6(*k);
  }
  sec.mass_per_length = m.number("mass_per_length");
  sec.rotary_inertia = m.vec3("rotary_inertia");
  sec.modulus = m.number("modulus");
  if (m.has("fibres")) {
    const YAML::Node list = m.value("fibres");
    if (!list.IsSequence() || list.size() < 3) {
      r.error(m.value_loc("fibres"),
              m.label("fibres") +
                  ": expected a list of at least 3 points [y, z] (the corners "
                  "of the section's convex outline), got " +
                  (list.IsSequence() ? std::to_string(list.size()) + " points" : describe(list)));
    } else {
      for (size_t i = 0; i < list.size(); ++i) {
        const auto p = read_numbers(r, list[i], r.value_loc(list[i], m.value_loc("fibres")),
                                    m.label("fibres") + "[" + std::to_string(i) + "]", 2);
        if (p) sec.fibres.push_back(Vec2((*p)[0], (*p)[1]));
      }
    }
  }

  // Material form: the mass follows from the density, so explicit mass terms would contradict it.
  if (material_form) {
    for (const char* key : {"mass_per_length", "rotary_inertia"})
      if (m.has(key) && !explicit_form)
        m.not_allowed(key, "with 'material' (the mass comes from the material's density)");
    for (const char* key : {"fibres", "modulus"})
      if (m.has(key) && !explicit_form)
        m.not_allowed(key, "with 'material' (the shape gives the fibres and the material the modulus)");
    if (const auto mat = m.ref("material", "a material name", !explicit_form)) {
      sec.material = *mat;
      sec.material_src = m.value_loc("material");
    }
    if (m.has("shape"))
      sec.shape = read_shape(r, m.value("shape"), m.value_loc("shape"), m.ctx());
    else if (!explicit_form)
      m.missing("shape");
  }
  return sec;
}

}  // namespace rf::model::detail
