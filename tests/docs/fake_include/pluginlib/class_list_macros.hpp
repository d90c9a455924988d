// FAKE <pluginlib/class_list_macros.hpp> for docs/hardware.md: everything is in tests/docs/hardware_fakes.h.
#pragma once
#include "tests/docs/hardware_fakes.h"
