// Metrics of one run on series with known answers (docs/scenarios.md defines each metric).
#include <string>

#include <gtest/gtest.h>

#include "sim/runner/metrics.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;

// force held at `value` for `steps` control steps of 1 ms, appended to s
void hold(MetricSeries& s, double value, int steps) {
  for (int k = 0; k < steps; ++k) {
    s.t.push_back(static_cast<double>(s.t.size()) * 0.001);
    s.force.push_back(value);
    s.position.push_back(0.0);
  }
}

TEST(Metrics, ContactLossesCountsEveryFallFromContactToNoForce) {
  MetricsInput in;
  in.desired_force = 10.0;
  MetricSeries s;
  hold(s, 0.0, 100);  // approach: no contact yet, no loss
  hold(s, 5.0, 100);  // impact
  hold(s, 0.0, 10);   // a bounce: loss 1
  hold(s, 10.0, 200);
  hold(s, 0.0, 50);  // the workpiece removed: loss 2
  EXPECT_EQ(metric(compute_metrics(s, in), "contact_losses"), 2.0);

  MetricSeries never;
  hold(never, 0.0, 300);
  EXPECT_EQ(metric(compute_metrics(never, in), "contact_losses"), 0.0);

  // pressing along -z: contact is a negative force; a positive one is no contact
  MetricsInput down;
  down.desired_force = -10.0;
  MetricSeries pulled;
  hold(pulled, -10.0, 100);
  hold(pulled, 0.5, 10);  // loss 1
  hold(pulled, -10.0, 100);
  EXPECT_EQ(metric(compute_metrics(pulled, down), "contact_losses"), 1.0);
}

}  // namespace
}  // namespace mvdc::sim
