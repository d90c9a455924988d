// Atomic file writing lives in framework/atomic_file.h; the runner's code names it mvdc::sim::.
#pragma once

#include "framework/atomic_file.h"

namespace mvdc::sim {
using mvdc::AtomicFile;
using mvdc::write_file_atomically;
}  // namespace mvdc::sim
