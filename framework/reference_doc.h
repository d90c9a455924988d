// The YAML reference (docs/yaml-reference.md), generated from the parameter declarations of every
// registered type; a test keeps the committed file equal to this output.
#pragma once

#include <string>

#include "framework/registry.h"

namespace mvdc {

std::string yaml_reference_markdown(const Registry& registry);

}  // namespace mvdc
