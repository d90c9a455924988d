// Every ```yaml block of docs/hardware.md (extracted by tests/docs/doc_blocks.cmake, its line
// numbers the page's) is a graph the loader accepts with the built-in types, with the page's safe
// defaults ("Safety values"): a force age limit, and for a torque command the torque and its rate.
#include <cstdio>
#include <sstream>
#include <string>

#include "framework/graph_builder.h"
#include "layers/builtins.h"

int main() {
  std::istringstream names(MVDC_HW_GRAPHS);
  int loaded = 0, failed = 0;
  for (std::string name; std::getline(names, name, ',');) {
    const std::string path = std::string(MVDC_HW_DIR) + "/" + name + ".yaml";
    try {
      const auto graph = mvdc::load_graph_file(path, mvdc::builtin_registry());
      std::printf("%s.yaml: %zu nodes on %d axes\n", name.c_str(), graph->nodes().size(), graph->axes());
      const mvdc::SafetyLimits& safety = graph->safety();
      bool commands_torque = false;
      for (const auto& node : graph->nodes())
        commands_torque =
            commands_torque || (node.role == mvdc::NodeRole::kCommand && !node.impl->commands_joint_positions());
      if (safety.max_force_age <= 0 ||
          (commands_torque && (safety.max_torque.empty() || safety.max_torque_rate <= 0.0))) {
        std::printf("%s.yaml: no safe defaults: safety.max_force_age%s must be set\n", name.c_str(),
                    commands_torque ? ", max_torque and max_torque_rate" : "");
        ++failed;
        continue;
      }
      ++loaded;
    } catch (const std::exception& e) {
      std::printf("%s.yaml: %s\n", name.c_str(), e.what());
      ++failed;
    }
  }
  std::printf("%d graphs loaded, %d refused\n", loaded, failed);
  return failed == 0 && loaded > 0 ? 0 : 1;
}
