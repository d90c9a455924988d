// A counting global allocator for the benchmarks and the allocation check: every operator new of
// the process (the framework's libmvdc.so included: the executable's definitions interpose) bumps
// one counter. Link alloc_counter.cc into the executable itself.
#pragma once

#include <cstdint>

namespace mvdc::bench {

/// operator new calls (any form, any thread) since the process started.
std::uint64_t allocations();

}  // namespace mvdc::bench
