// libFuzzer harness: mvdc::load_graph_string (a graph file).
// Built by tests/fuzz/CMakeLists.txt with MVDC_FUZZ=ON and clang; run by scripts/fuzz.sh.
// A finding prints what escaped and aborts, so libFuzzer saves the reproducer (crash-*).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "tests/fuzz/targets.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mvdc::fuzz::setup_fixture(MVDC_SOURCE_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const mvdc::fuzz::Result r = mvdc::fuzz::check_graph(input);
  if (r.outcome == mvdc::fuzz::Outcome::kFinding) {
    std::fprintf(stderr, "\n==mvdc-fuzz== finding in check_graph: %s\n", r.what.c_str());
    std::abort();
  }
  return r.outcome == mvdc::fuzz::Outcome::kSkipped ? -1 : 0;  // -1: keep out of the corpus
}
