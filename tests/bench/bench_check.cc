// The assertions behind the benchmarks (a CTest test, not timed): every configured graph equals its
// hand-written twin bit for bit over thousands of steps (missed cycles, bad periods and non-finite
// inputs included), and Controller::step never touches the heap.
#include <cmath>
#include <cstdio>

#include "tests/bench/compare.h"

namespace {

template <int N, int J, class Hand>
bool run(const char* name, const std::shared_ptr<const mvdc::Graph>& graph, const mvdc::bench::HandParams<N>& params) {
  using namespace mvdc::bench;
  bool ok = true;
  for (const bool faults : {false, true}) {
    Hand hand(params);
    const auto samples = make_samples<N, J>(4096, faults);
    const CompareResult r = compare_with_hand<N, J>(graph, hand, samples, 20000, faults);
    const bool equal = r.mismatch.empty();
    std::printf("%-8s %-22s %6ld steps  outputs %s  %llu allocations in Controller::step\n", name,
                faults ? "(odd dt, non-finite)" : "(clean inputs)", r.steps, equal ? "bitwise equal" : "DIFFER",
                static_cast<unsigned long long>(r.allocations));
    if (!equal) std::printf("  first difference: %s\n", r.mismatch.c_str());
    ok = ok && equal && r.allocations == 0;
  }
  return ok;
}

}  // namespace

int main() {
  using namespace mvdc::bench;
  bool ok = true;
  // the checks can fail: the counter sees the framework's allocations (libmvdc.so) ...
  const std::uint64_t before = mvdc::test::operator_new_calls();
  const auto graph = graph_2d();
  if (mvdc::test::operator_new_calls() == before) {
    std::printf("self-test: the counting allocator saw no allocation while a graph was built\n");
    ok = false;
  }
  // ... and the comparison sees a one-ulp change of one gain
  {
    HandParams<2> off = hand_params_2d();
    off.impedance_stiffness(1, 1) = std::nextafter(off.impedance_stiffness(1, 1), 1e9);
    Hand2d hand(off);
    if (compare_with_hand<2, 2>(graph, hand, make_samples<2, 2>(64), 64, false).mismatch.empty()) {
      std::printf("self-test: a one-ulp change of the impedance stiffness went unnoticed\n");
      ok = false;
    }
  }
  ok = run<2, 2, Hand2d>("2d", graph, hand_params_2d()) && ok;
  ok = run<3, 7, Hand3d>("3d", graph_3d(), hand_params_3d()) && ok;
  ok = run<3, 7, Hand3dFull>("3d_full", graph_3d_full(), hand_params_3d_full()) && ok;
  std::printf("%s\n", ok ? "bench_check: OK" : "bench_check: FAILED");
  return ok ? 0 : 1;
}
