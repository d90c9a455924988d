// Force feedback of the wrong sign (kFaultWrongForceSign, framework/wrong_sign_detector.h): the
// paper scenario with the force the controller reads negated drives the tool into the workpiece;
// the fault stops it early, with zero torque until reset. The right sign never trips it, at the
// scenario's 10 ms dead time or at 40 ms (an impact that rebounds while the late force still grows).
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/reliability/paper_loop.h"

namespace mvdc::sim {
namespace {

double peak(const std::vector<PaperStep>& run, std::size_t from, std::size_t to) {
  double p = 0.0;
  for (std::size_t k = from; k < std::min(to, run.size()); ++k) p = std::max(p, run[k].force);
  return p;
}

long first_contact(const std::vector<PaperStep>& run) {
  for (std::size_t k = 0; k < run.size(); ++k)
    if (run[k].force > 0.0) return static_cast<long>(k);
  return -1;
}

TEST(WrongForceSign, FlippedSignFaultsBeforeTheForceRunsAway) {
  const auto run = run_paper(nullptr, -1.0, 3.0);
  const long trip = first_with(run, kFaultWrongForceSign), contact = first_contact(run);
  ASSERT_GE(trip, 0);
  ASSERT_GE(contact, 0);
  std::printf("wrong sign: contact at %.3f s, trip at %.3f s, |F| %.1f N at the trip, %.1f N over the run\n",
              run[contact].t, run[trip].t, run[trip].force, peak(run, 0, run.size()));
  for (std::size_t k = trip; k < run.size(); ++k) {
    ASSERT_TRUE(run[k].faults & kFaultWrongForceSign) << k;  // latched
    ASSERT_EQ(run[k].torque, 0.0) << k;
  }
  EXPECT_NEAR(run[contact].t, 0.633, 1e-9);
  EXPECT_NEAR(run[trip].t, 0.696, 1e-9);      // 63 ms after contact: the late force crosses 20 N
  EXPECT_LT(run[trip].force, 35.0);           // 29.6 N measured (the sensed force is 10 ms late: 20 N)
  EXPECT_LT(peak(run, 0, run.size()), 35.0);  // 30.6 N: zero torque from the trip on
}

TEST(WrongForceSign, FlippedSignWithTheDetectorOffRunsAway) {
  const auto run = run_paper(paper_graph("safety: {wrong_sign_window: 0}"), -1.0, 3.0);
  EXPECT_EQ(first_with(run, kFaultWrongForceSign), -1);
  std::printf("wrong sign, detector off: %.1f N over the run\n", peak(run, 0, run.size()));
  EXPECT_GT(peak(run, 0, run.size()), 4000.0);  // 4991 N measured, then the tool falls through
}

TEST(WrongForceSign, RightSignNeverTripsAtAnyDeadTime) {
  for (const double dead_time : {0.0, 0.01, 0.02, 0.03, 0.04, 0.05}) {
    const auto run = run_paper(nullptr, 1.0, 3.0, dead_time);
    EXPECT_EQ(first_with(run, kFaultWrongForceSign), -1) << dead_time;
    std::printf("right sign, dead time %.0f ms: peak %.1f N\n", 1e3 * dead_time, peak(run, 0, run.size()));
    EXPECT_GT(peak(run, 0, run.size()), 10.0);  // it presses: 10.2 .. 26.2 N measured
  }
}

}  // namespace
}  // namespace mvdc::sim
