// The one counting allocator of the tests and benchmarks: every global operator new / delete
// (plain, array, nothrow, aligned, sized) and, on glibc, malloc / calloc / realloc / free and the
// aligned allocators (Eigen allocates through malloc, not operator new) are replaced by versions
// that count each allocation, in any thread, since the process started. The replacement is the
// executable's: link the target mvdc_test_counting_allocator (tests/support/CMakeLists.txt) into
// an executable of its own, so that no other test is touched. It bypasses a sanitizer's allocator
// (scripts/sanitize.sh leaves its users out).
#pragma once

#include <cstdint>

namespace mvdc::test {

/// operator new calls (any form) since the process started.
std::uint64_t operator_new_calls();

/// malloc-family calls (malloc, calloc, realloc, memalign, aligned_alloc, posix_memalign) since the
/// process started; operator new goes through them too. Always 0 without glibc.
std::uint64_t malloc_calls();

/// Allocations from its construction on: `AllocationCount count; ...; count.news()`.
class AllocationCount {
 public:
  AllocationCount() : news_(operator_new_calls()), mallocs_(malloc_calls()) {}
  std::uint64_t news() const { return operator_new_calls() - news_; }
  std::uint64_t mallocs() const { return malloc_calls() - mallocs_; }

 private:
  std::uint64_t news_, mallocs_;
};

}  // namespace mvdc::test
