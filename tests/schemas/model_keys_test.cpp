// tests/schemas/model_keys_test.cpp — the readers' key tables against their schemas, both ways: the model
// file's (model/model_keys.hpp) against schemas/model.schema.json and the study file's (study/study_keys.hpp)
// against schemas/study.schema.json. Every table has its object in the schema and every object of the schema
// has its table, with the same keys, required keys, JSON types, numeric bounds, enum values and defaults; and
// the model tables' defaults are those of the Spec structs a file without the key gets.
#include "model/model_keys.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "model/spec.hpp"
#include "study/study_keys.hpp"
#include "tests/test_utils/paths.hpp"

namespace rf::model {
namespace {

using nlohmann::json;

/// A reader's key tables and the schema they stand for.
struct Reader {
  const char* name;
  const char* schema_file;
  const std::vector<const KeyTable*>& (*tables)();
};
const Reader kReaders[] = {{"Model", "schemas/model.schema.json", &model_key_tables},
                           {"Study", "schemas/study.schema.json", &study::study_key_tables}};

// The schema of the reader under test (set by the fixture).
const json* current_schema = nullptr;

const json& schema() { return *current_schema; }

json load_schema(const char* file) {
  std::ifstream in(rf::test::source_path(file));
  return json::parse(in);
}

class KeyTables : public ::testing::TestWithParam<Reader> {
 protected:
  void SetUp() override {
    schema_ = load_schema(GetParam().schema_file);
    current_schema = &schema_;
  }
  void TearDown() override { current_schema = nullptr; }
  const std::vector<const KeyTable*>& tables() const { return GetParam().tables(); }
  json schema_;
};

// "#/$defs/beam" -> the node.
const json& at_pointer(const std::string& pointer) {
  return pointer == "#" ? schema() : schema().at(json::json_pointer(pointer.substr(1)));
}

// The node a property stands for, through local $refs.
const json& resolve(const json& node) {
  const json* n = &node;
  while (n->is_object() && n->contains("$ref")) n = &at_pointer(n->at("$ref").get<std::string>());
  return *n;
}

std::string json_type_of(const json& value) {
  if (value.is_boolean()) return "boolean";
  if (value.is_number_integer()) return "integer";
  if (value.is_number()) return "number";
  if (value.is_string()) return "string";
  if (value.is_array()) return "array";
  return "object";
}

// The JSON types a property accepts: its "type", or those of its const / enum values, or of its alternatives.
std::set<std::string> schema_types(const json& property) {
  const json& p = resolve(property);
  std::set<std::string> types;
  if (p.contains("type")) {
    if (p["type"].is_string()) types.insert(p["type"].get<std::string>());
    else for (const auto& t : p["type"]) types.insert(t.get<std::string>());
  } else if (p.contains("const")) {
    types.insert(json_type_of(p["const"]));
  } else if (p.contains("enum")) {
    for (const auto& v : p["enum"]) types.insert(json_type_of(v));
  } else if (p.contains("oneOf") || p.contains("anyOf")) {
    for (const auto& alt : p[p.contains("oneOf") ? "oneOf" : "anyOf"])
      for (const auto& t : schema_types(alt)) types.insert(t);
  }
  return types;
}

bool same_range(const Range& a, const Range& b) {
  return a.lo == b.lo && a.hi == b.hi && (a.lo == -kInf || a.lo_open == b.lo_open) &&
         (a.hi == kInf || a.hi_open == b.hi_open);
}

// The bounds of a number, of each number of a list (its "items"), or of the first alternative that has any.
std::optional<Range> schema_range(const json& property) {
  const json& p = resolve(property);
  Range r;
  bool any = false;
  if (p.contains("minimum")) r.lo = p["minimum"].get<double>(), any = true;
  if (p.contains("exclusiveMinimum")) r.lo = p["exclusiveMinimum"].get<double>(), r.lo_open = true, any = true;
  if (p.contains("maximum")) r.hi = p["maximum"].get<double>(), any = true;
  if (p.contains("exclusiveMaximum")) r.hi = p["exclusiveMaximum"].get<double>(), r.hi_open = true, any = true;
  if (any) return r;
  if (p.contains("items") && p["items"].is_object()) return schema_range(p["items"]);
  if (p.contains("oneOf"))
    for (const auto& alt : p["oneOf"])
      if (const auto alt_range = schema_range(alt)) return alt_range;
  return std::nullopt;
}

// The range the reader accepts for a key: an integer is also bounded by int's, unless its choices bound it.
Range reader_range(const Key& key) {
  Range r = key.range;
  if (key.type == ValueType::Integer && key.choices.empty()) {
    r.lo = std::max(r.lo, -double(INT_MAX));
    r.hi = std::min(r.hi, double(INT_MAX));
  }
  return r;
}

std::set<std::string> schema_enum(const json& property) {
  const json& p = resolve(property);
  std::set<std::string> values;
  if (p.contains("const")) values.insert(p["const"].is_string() ? p["const"].get<std::string>() : p["const"].dump());
  if (p.contains("enum"))
    for (const auto& v : p["enum"]) values.insert(v.is_string() ? v.get<std::string>() : v.dump());
  return values;
}

// The table's default as JSON (null when it has none).
json default_as_json(const KeyDefault& d) {
  if (const auto* x = std::get_if<double>(&d)) return *x;
  if (const auto* i = std::get_if<int>(&d)) return *i;
  if (const auto* b = std::get_if<bool>(&d)) return *b;
  if (const auto* s = std::get_if<std::string>(&d)) return *s;
  if (const auto* v = std::get_if<std::vector<double>>(&d)) return *v;
  return nullptr;
}

bool same_default(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (!same_default(a[i], b[i])) return false;
    return true;
  }
  return a == b;
}

std::set<std::string> key_names(const KeyTable& t) {
  const auto names = t.names();
  return {names.begin(), names.end()};
}

// Every object of the schema that lists its properties: "#", "#/$defs/beam", "#/$defs/analysis/oneOf/1"...
void collect_objects(const json& node, const std::string& pointer, std::vector<std::string>& out) {
  if (node.is_object()) {
    if (node.value("type", json()) == "object" && node.contains("properties")) out.push_back(pointer);
    for (auto it = node.begin(); it != node.end(); ++it)
      collect_objects(it.value(), pointer + "/" + it.key(), out);
  } else if (node.is_array()) {
    for (size_t i = 0; i < node.size(); ++i) collect_objects(node[i], pointer + "/" + std::to_string(i), out);
  }
}

TEST_P(KeyTables, EveryTableHasItsObjectInTheSchema) {
  for (const KeyTable* t : tables()) {
    SCOPED_TRACE(t->schema_object);
    const json& object = at_pointer(t->schema_object);
    ASSERT_TRUE(object.is_object());
    EXPECT_EQ(object.value("type", json()), "object");
    EXPECT_EQ(object.value("additionalProperties", json()), false) << "the reader rejects unknown keys";
  }
}

TEST_P(KeyTables, EveryObjectOfTheSchemaHasItsTable) {
  std::vector<std::string> objects;
  collect_objects(schema(), "#", objects);
  ASSERT_GE(objects.size(), 5u);
  std::set<std::string> with_table;
  for (const KeyTable* t : tables()) EXPECT_TRUE(with_table.insert(t->schema_object).second) << t->schema_object;
  for (const auto& pointer : objects) EXPECT_TRUE(with_table.count(pointer)) << pointer << " has no key table";
}

TEST_P(KeyTables, TablesAndSchemaHaveTheSameKeys) {
  for (const KeyTable* t : tables()) {
    SCOPED_TRACE(t->schema_object);
    std::set<std::string> in_schema;
    for (const auto& item : at_pointer(t->schema_object)["properties"].items()) in_schema.insert(item.key());
    EXPECT_EQ(key_names(*t), in_schema);
    EXPECT_EQ(key_names(*t).size(), t->keys.size()) << "a key is listed twice";
  }
}

TEST_P(KeyTables, TablesAndSchemaRequireTheSameKeys) {
  for (const KeyTable* t : tables()) {
    SCOPED_TRACE(t->schema_object);
    std::set<std::string> in_schema, in_table;
    for (const auto& k : at_pointer(t->schema_object).value("required", json::array()))
      in_schema.insert(k.get<std::string>());
    for (const Key& k : t->keys)
      if (k.always_required) in_table.insert(k.name);
    EXPECT_EQ(in_table, in_schema);
  }
}

TEST_P(KeyTables, TablesAndSchemaGiveTheSameTypes) {
  for (const KeyTable* t : tables()) {
    const json& properties = at_pointer(t->schema_object)["properties"];
    for (const Key& k : t->keys) {
      if (!properties.contains(k.name)) continue;  // reported by TablesAndSchemaHaveTheSameKeys
      const auto types = json_types(k.type);
      EXPECT_EQ(schema_types(properties[k.name]), std::set<std::string>(types.begin(), types.end()))
          << t->schema_object << ": " << k.name;
    }
  }
}

TEST_P(KeyTables, TablesAndSchemaGiveTheSameBounds) {
  for (const KeyTable* t : tables()) {
    const json& properties = at_pointer(t->schema_object)["properties"];
    for (const Key& k : t->keys) {
      if (!properties.contains(k.name)) continue;
      const Range reader = reader_range(k);
      const Range in_schema = schema_range(properties[k.name]).value_or(kAnyNumber);
      EXPECT_TRUE(same_range(reader, in_schema))
          << t->schema_object << ": " << k.name << ": reader " << reader.str() << ", schema " << in_schema.str();
    }
  }
}

TEST_P(KeyTables, TablesAndSchemaGiveTheSameChoices) {
  for (const KeyTable* t : tables()) {
    const json& properties = at_pointer(t->schema_object)["properties"];
    for (const Key& k : t->keys) {
      if (!properties.contains(k.name)) continue;
      EXPECT_EQ(std::set<std::string>(k.choices.begin(), k.choices.end()), schema_enum(properties[k.name]))
          << t->schema_object << ": " << k.name;
    }
  }
}

TEST_P(KeyTables, TablesAndSchemaGiveTheSameDefaults) {
  for (const KeyTable* t : tables()) {
    const json& properties = at_pointer(t->schema_object)["properties"];
    for (const Key& k : t->keys) {
      if (!properties.contains(k.name)) continue;
      const json reader = default_as_json(k.fallback);
      const json in_schema = resolve(properties[k.name]).value("default", properties[k.name].value("default", json()));
      EXPECT_TRUE(same_default(reader, in_schema))
          << t->schema_object << ": " << k.name << ": reader " << reader.dump() << ", schema " << in_schema.dump();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Readers, KeyTables, ::testing::ValuesIn(kReaders),
                         [](const ::testing::TestParamInfo<Reader>& info) { return std::string(info.param.name); });

// A key's default as the table gives it.
template <class T>
T table_default(const KeyTable& t, const std::string& key) {
  const Key* k = t.find(key);
  EXPECT_NE(k, nullptr) << key;
  return k ? std::get<T>(k->fallback) : T{};
}

TEST(ModelKeys, TableDefaultsAreTheSpecDefaults) {
  const StaticAnalysisSpec st;
  EXPECT_EQ(table_default<std::string>(kStaticAnalysisKeys, "type"), AnalysisSpec().type);
  EXPECT_EQ(table_default<int>(kStaticAnalysisKeys, "load_steps"), st.load_steps);
  EXPECT_EQ(table_default<int>(kStaticAnalysisKeys, "max_load_steps"), st.max_load_steps);
  EXPECT_EQ(table_default<double>(kStaticAnalysisKeys, "min_step"), st.min_step);
  EXPECT_EQ(table_default<int>(kStaticAnalysisKeys, "max_iterations"), st.max_iterations);
  EXPECT_EQ(table_default<double>(kStaticAnalysisKeys, "residual_tolerance"), st.residual_tolerance);
  EXPECT_EQ(table_default<double>(kStaticAnalysisKeys, "increment_tolerance"), st.increment_tolerance);
  const DynamicAnalysisSpec dy;
  EXPECT_EQ(table_default<double>(kDynamicAnalysisKeys, "output_interval"), dy.output_interval);
  EXPECT_EQ(table_default<double>(kDynamicAnalysisKeys, "rho_inf"), dy.rho_inf);
  EXPECT_EQ(table_default<int>(kDynamicAnalysisKeys, "max_iterations"), dy.max_iterations);
  EXPECT_EQ(table_default<double>(kDynamicAnalysisKeys, "tolerance"), dy.tolerance);
  EXPECT_EQ(table_default<bool>(kDynamicAnalysisKeys, "adaptive"), dy.adaptive);
  EXPECT_EQ(table_default<double>(kDynamicAnalysisKeys, "min_step"), dy.min_step);
  EXPECT_EQ(table_default<double>(kDynamicAnalysisKeys, "error_tolerance"), dy.error_tolerance);
  EXPECT_EQ(table_default<std::string>(kDynamicAnalysisKeys, "initial_state"), dy.initial_state);
  const ModalAnalysisSpec mo;
  EXPECT_EQ(table_default<int>(kModalAnalysisKeys, "modes"), mo.modes);
  EXPECT_EQ(table_default<std::string>(kModalAnalysisKeys, "about"), mo.about);
  for (const char* k : {"load_steps", "max_load_steps", "max_iterations"})  // about: static's equilibrium
    EXPECT_EQ(table_default<int>(kModalAnalysisKeys, k), table_default<int>(kStaticAnalysisKeys, k)) << k;
  for (const char* k : {"min_step", "residual_tolerance", "increment_tolerance"})
    EXPECT_EQ(table_default<double>(kModalAnalysisKeys, k), table_default<double>(kStaticAnalysisKeys, k)) << k;
  EXPECT_EQ(table_default<std::string>(kLinearizeAnalysisKeys, "about"), LinearizeAnalysisSpec().about);
  for (const char* k : {"load_steps", "max_load_steps", "max_iterations"})  // about: static's equilibrium
    EXPECT_EQ(table_default<int>(kLinearizeAnalysisKeys, k), table_default<int>(kStaticAnalysisKeys, k)) << k;
  for (const char* k : {"min_step", "residual_tolerance", "increment_tolerance"})
    EXPECT_EQ(table_default<double>(kLinearizeAnalysisKeys, k), table_default<double>(kStaticAnalysisKeys, k)) << k;
  const OutputSpec out;
  EXPECT_EQ(table_default<bool>(kOutputKeys, "all_steps"), out.all_steps);
  EXPECT_EQ(table_default<bool>(kOutputKeys, "png_plots"), out.png_plots);
  EXPECT_EQ(table_default<double>(kMaterialKeys, "density"), MaterialSpec().density);
  EXPECT_EQ(SupportSpec().kind, SupportSpec::Kind::Clamp);
  EXPECT_EQ(table_default<std::string>(kSupportKeys, "type"), "clamp");
  EXPECT_EQ(table_default<bool>(kLoadKeys, "follower"), LoadSpec().follower);
  const JointSpec joint;
  EXPECT_EQ(table_default<double>(kJointKeys, "stiffness"), joint.stiffness);
  EXPECT_EQ(table_default<double>(kJointKeys, "damping"), joint.damping);
  EXPECT_EQ(table_default<double>(kJointKeys, "rest"), joint.rest);
  auto as_vector = [](const auto& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  EXPECT_EQ(table_default<std::vector<double>>(kJointKeys, "axis"), as_vector(joint.axis));
  EXPECT_EQ(table_default<std::vector<double>>(kArcKeys, "axis"), as_vector(ArcSpec().axis));
  const RigidBodySpec body;
  EXPECT_EQ(table_default<std::vector<double>>(kRigidBodyKeys, "position"), as_vector(body.position));
  const Quat q = body.orientation;
  EXPECT_EQ(table_default<std::vector<double>>(kRigidBodyKeys, "orientation"),
            (std::vector<double>{q.w(), q.x(), q.y(), q.z()}));
}

}  // namespace
}  // namespace rf::model
