// The declared metrics (runner/metric_schema.h): compute_metrics gives exactly them, in their
// order; the expect: names come from them; docs/scenarios.md's metrics table is generated from them.
#include "runner/metric_schema.h"

#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "runner/metrics.h"
#include "scenario/expectations.h"
#include "test_paths.h"

namespace mvdc::sim::metric_schema {
namespace {

TEST(MetricSchema, ComputeMetricsGivesTheDeclaredNamesInOrder) {
  const Metrics m = compute_metrics(MetricSeries{}, MetricsInput{});
  ASSERT_EQ(m.size(), std::size_t{kSummaryCount});
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].first, summary_metrics()[i].name);
  EXPECT_EQ(m[kDesiredForce].first, "desired_force");
  EXPECT_EQ(m[kFrictionForceMean].first, "friction_force_mean");
  EXPECT_EQ(summary_metric_names().size(), std::size_t{kSummaryCount});
  EXPECT_EQ(analysis_metric_names().front(), "delay_margin_s");
  EXPECT_EQ(analysis_metric_names().size(), 7u);
}

TEST(MetricSchema, EachMetricIsDeclaredOnceWithADefinition) {
  std::set<std::string_view> seen;
  for (const auto& list : {summary_metrics(), analysis_metrics()}) {
    for (const Metric& m : list) {
      EXPECT_TRUE(seen.insert(m.name).second) << m.name;
      EXPECT_FALSE(m.description.empty()) << m.name;
    }
  }
}

TEST(MetricSchema, ScenariosDocMetricsTableIsGeneratedFromTheDeclaration) {
  const std::string page = test::read_text(test::source_path("docs/scenarios.md"));
  ASSERT_FALSE(page.empty());
  EXPECT_EQ(page, with_generated_metrics_table(page))
      << "regenerate: mvdc_print_metrics_table docs/scenarios.md > new && mv new docs/scenarios.md";
  EXPECT_NE(page.find("| `settling_time` | s | from the integral switching on"), std::string::npos);
  EXPECT_THROW(with_generated_metrics_table("# none\n"), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim::metric_schema
