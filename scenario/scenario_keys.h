// The declared keys of a scenario file, section by section: the readers (scenario.cc,
// robot_spec.cc) bind to them (MappingReader::declare_keys) and read through them, and
// `mvdc reference` prints them after the graph part (framework/reference_doc.h).
#pragma once

#include <string_view>
#include <vector>

#include "framework/param_decl.h"
#include "framework/reference_doc.h"

namespace mvdc::sim::scenario_keys {

const KeySection& top_level();
/// robot: with `type` the robot type `type` (scenario/robots/<type>.h); std::logic_error for none.
const KeySection& robot(std::string_view type);
const KeySection& joint_friction();
const KeySection& position_servo();  ///< robot.position_servo (either type)
const KeySection& tool();            ///< robot.tool (type: urdf)
const KeySection& environment();
const KeySection& object();
const KeySection& sensors();
const KeySection& force_sensor();
const KeySection& proximity_sensor();
const KeySection& wrist_sensor();        ///< sensors.wrist
const KeySection& wrist_sensor_frame();  ///< sensors.wrist.frame
const KeySection& event();
const KeySection& outputs();
const KeySection& metrics();

/// Every section above, in reference order.
std::vector<const KeySection*> all();
/// The scenario part of the reference.
ReferencePart reference_part();

}  // namespace mvdc::sim::scenario_keys
