// The plugin ABI version, alone: what the host and a plugin compare (framework/plugin_api.h), and
// what `mvdc --version` prints without loading anything of mvdc (tools/cli/launcher.cc).
#pragma once

#include <cstdint>

namespace mvdc {

/// Bumped whenever a type crossing the plugin boundary changes layout or meaning.
inline constexpr std::uint32_t kPluginAbiVersion =
    5;  // 2: linear_model, regulation; 3: run-time inputs, RobotState::task_inertia;
        // 4: SensorSignals::wrench, joint position commands (ControlOutput, Node); 5: Node::waypoints

}  // namespace mvdc
