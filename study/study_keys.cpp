// study/study_keys.cpp — the key tables of study/study_keys.hpp.
#include "study/study_keys.hpp"

namespace rf::study {

using namespace model;  // key constructors

// clang-format off
const KeyTable kStudyKeys{"#", {
    string_key("title"),
    string_key("base").required(),
    map_key("set"),
    map_key("designs").required(),
    list_key("criteria"),
    number_key("timeout", kPositive),
}};

const KeyTable kDesignsKeys{"#/$defs/designs", {
    map_key("grid"),
    typed_key("table", ValueType::ListOrFile),
    map_key("sample"),
}};

const KeyTable kRangeKeys{"#/$defs/gridValues/anyOf/1", {
    number_key("from").required(),
    number_key("to").required(),
    integer_key("count", kAtLeastOne).required(),
    boolean_key("log").or_default(false),
}};

const KeyTable kSampleKeys{"#/$defs/sample", {
    choice_key("method", {"latin_hypercube", "random"}).required(),
    integer_key("count", kAtLeastOne).required(),
    integer_key("seed", kNonNegative).or_default(1),
    map_key("parameters").required(),
}};

const KeyTable kBoundsKeys{"#/$defs/sample/properties/parameters/additionalProperties", {
    number_key("min").required(),
    number_key("max").required(),
    boolean_key("log").or_default(false),
}};

const KeyTable kCriterionKeys{"#/$defs/criterion", {
    string_key("name").required(),
    string_key("point"),
    string_key("beam"),
    string_key("reaction"),
    string_key("joint"),
    integer_key("mode", kAtLeastOne),
    integer_key("element", kNonNegative),
    string_key("quantity"),
    choice_key("of", {"final", "max", "min", "max_abs"}),
    string_key("expression"),
    number_key("min"),
    number_key("max"),
}};
// clang-format on

const std::vector<const KeyTable*>& study_key_tables() {
  static const std::vector<const KeyTable*> all = {&kStudyKeys,  &kDesignsKeys, &kRangeKeys,
                                                   &kSampleKeys, &kBoundsKeys,  &kCriterionKeys};
  return all;
}

}  // namespace rf::study
