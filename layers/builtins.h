// The built-in node and virtual-force types (layers/, virtual_forces/), registered explicitly: a
// static linker would drop self-registering objects. Library mvdc_builtins (mvdc::builtins),
// above the core: the core (framework/) knows no type by name.
#pragma once

#include "framework/registry.h"

namespace mvdc {

/// Adds every built-in type to `registry` (throws DuplicateTypeError if one is there already).
void register_builtins(Registry& registry);

/// A registry holding exactly the built-in types, built once (thread-safe); what the command
/// line tool, the simulator and the Python module build their graphs with.
const Registry& builtin_registry();

}  // namespace mvdc
