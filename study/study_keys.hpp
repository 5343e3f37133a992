// study/study_keys.hpp — every map of the study file and the keys it accepts (model/key_table.hpp), as
// model/model_keys.hpp does for the model file; tests/schemas/model_keys_test checks that
// schemas/study.schema.json says the same.
#pragma once
#include <vector>

#include "model/key_table.hpp"

namespace rf::study {

extern const model::KeyTable kStudyKeys;      // the top level
extern const model::KeyTable kDesignsKeys;    // designs
extern const model::KeyTable kRangeKeys;      // a grid axis as {from, to, count, log}
extern const model::KeyTable kSampleKeys;     // designs: sample
extern const model::KeyTable kBoundsKeys;     // a sampled parameter's {min, max, log}
extern const model::KeyTable kCriterionKeys;  // criteria[i]

/// All of the above.
const std::vector<const model::KeyTable*>& study_key_tables();

}  // namespace rf::study
