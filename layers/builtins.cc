// Explicit registration of the built-in types: one line per type (tests/framework/registry_test.cc
// checks every name is here).
#include "layers/builtins.h"

#include "layers/impedance.h"
#include "layers/joint_position_command.h"
#include "layers/target.h"
#include "layers/trajectory.h"
#include "layers/virtual_dynamics.h"
#include "virtual_forces/delayed_external_force.h"
#include "virtual_forces/force_error_integral.h"
#include "virtual_forces/proximity_force.h"

namespace mvdc {

void register_builtins(Registry& registry) {
  registry.add_node_type(target_type());
  registry.add_node_type(trajectory_type());
  registry.add_node_type(virtual_dynamics_type());
  registry.add_node_type(impedance_type());
  registry.add_node_type(joint_position_command_type());
  registry.add_virtual_force_type(delayed_external_force_type());
  registry.add_virtual_force_type(force_error_integral_type());
  registry.add_virtual_force_type(proximity_force_type());
}

const Registry& builtin_registry() {
  static const Registry builtins = [] {
    Registry r;
    register_builtins(r);
    return r;
  }();
  return builtins;
}

}  // namespace mvdc
