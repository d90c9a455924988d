// FAKE <hardware_interface/types/hardware_interface_type_values.hpp> for docs/hardware.md: everything is in tests/docs/hardware_fakes.h.
#pragma once
#include "tests/docs/hardware_fakes.h"
