// model/model_keys.hpp — every map of the model file and the keys it accepts (model/key_table.hpp): the one
// definition of the format's keys, types, ranges and defaults. The reader reads each map against its table;
// tests/schemas/model_keys_test checks that schemas/model.schema.json says the same.
#pragma once
#include <vector>

#include "model/key_table.hpp"

namespace rf::model {

extern const KeyTable kModelKeys;            // the top level
extern const KeyTable kMaterialKeys;         // materials: NAME
extern const KeyTable kShapeKeys;            // a section's shape
extern const KeyTable kSectionKeys;          // a beam's (or a station's) section
extern const KeyTable kArcKeys;              // a beam's arc
extern const KeyTable kBeamKeys;             // beams[i]
extern const KeyTable kBeamStationKeys;      // beams[i].stations[j]
extern const KeyTable kRigidBodyKeys;        // rigid_bodies[i]
extern const KeyTable kJointKeys;            // joints[i]
extern const KeyTable kTimeProfileKeys;      // a load's profile, a joint's motion or force
extern const KeyTable kSupportKeys;          // supports[i]
extern const KeyTable kLoadKeys;             // loads[i]
extern const KeyTable kStaticAnalysisKeys;   // analysis, type: static
extern const KeyTable kDynamicAnalysisKeys;  // analysis, type: dynamic
extern const KeyTable kModalAnalysisKeys;    // analysis, type: modal
extern const KeyTable kLinearizeAnalysisKeys;  // analysis, type: linearize
extern const KeyTable kLinearInputKeys;        // analysis.inputs[i] (linearize)
extern const KeyTable kLinearOutputKeys;       // analysis.outputs[i] (linearize)
extern const KeyTable kOutputKeys;           // outputs
extern const KeyTable kSurfaceKeys;          // surfaces[i]
extern const KeyTable kControllerKeys;       // controllers[i] (type: pid)
extern const KeyTable kStateFeedbackKeys;    // controllers[i] (type: state_feedback)
extern const KeyTable kControllerMeasureKeys;  // controllers[i].measure
extern const KeyTable kSensorKeys;             // controllers[i].sensor
extern const KeyTable kStateSensorKeys;        // controllers[i].sensor (type: state_feedback)

/// All of the above.
const std::vector<const KeyTable*>& model_key_tables();

}  // namespace rf::model
