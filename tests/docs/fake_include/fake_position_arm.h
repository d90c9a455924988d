// FAKE <fake_position_arm.h> for docs/hardware.md: everything is in tests/docs/hardware_fakes.h.
#pragma once
#include "tests/docs/hardware_fakes.h"
