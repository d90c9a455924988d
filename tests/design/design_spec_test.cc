// The design spec reader (sim/design/design_spec.h): a good spec read back, the grid values in
// closed form, and every bad input reported at once, located in the spec.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../runner/test_paths.h"
#include "sim/design/design_spec.h"

namespace mvdc::design {
namespace {

using test::source_path;

const std::string kFixture = "tests/design/data/delay_zeta.yaml";

TEST(DesignSpec, ReadsTheSampleSpecFieldByField) {
  std::vector<Diagnostic> warnings;
  const DesignSpec s = load_design_spec(source_path(kFixture), &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(s.file, source_path(kFixture));
  EXPECT_EQ(s.scenario, source_path("graphs/paper/delay_sweep.yaml"));
  EXPECT_EQ(s.case_name, "zeta_3");
  EXPECT_EQ(s.sets, (std::vector<std::string>{"outputs.trace=false", "metrics.settle_band=0.02"}));
  ASSERT_EQ(s.parameters.size(), 1u);
  const DesignParameter& z = s.parameters[0];
  EXPECT_EQ(z.name, "zeta");
  EXPECT_EQ(z.paths, (std::vector<std::string>{"controller.nodes.admittance.damping_ratio",
                                               "controller.nodes.force_control.damping_ratio"}));
  EXPECT_EQ(z.scale, DesignParameter::Scale::kLog);
  EXPECT_EQ(z.low, 1.0);
  EXPECT_EQ(z.high, 10.0);
  EXPECT_EQ(z.levels, 7);
  EXPECT_EQ(z.mark.line, 6);
  EXPECT_EQ(z.mark.column, 3);
  ASSERT_EQ(s.conditions.size(), 1u);
  const DesignCondition& c = s.conditions[0];
  EXPECT_EQ(c.name, "dead_time");
  EXPECT_EQ(c.distribution.path, "sensors.force.dead_time");
  EXPECT_EQ(c.distribution.kind, sim::Distribution::Kind::kUniform);
  EXPECT_EQ(c.distribution.a, 0.005);
  EXPECT_EQ(c.distribution.b, 0.03);
  EXPECT_EQ(c.nominal, "0.01");  // the scenario's own dead time
  ASSERT_EQ(s.requirements.size(), 2u);
  EXPECT_EQ(s.requirements[0].condition.text(), "delay_margin_s > 1.2 * dead_time");
  EXPECT_EQ(s.requirements[0].probability, 0.95);
  EXPECT_EQ(s.requirements[0].name, "delay_margin_s > 1.2 * dead_time");
  EXPECT_EQ(s.requirements[1].name, "settles");
  EXPECT_EQ(s.objective.expression.text(), "settling_time");
  EXPECT_TRUE(s.objective.minimize);
  EXPECT_EQ(s.max_samples, 160);
  EXPECT_EQ(s.batch, 16);
  EXPECT_EQ(s.compare_samples, 50);
  EXPECT_EQ(s.baseline, (std::vector<std::string>{"3"}));
  EXPECT_EQ(s.text, test::read_text(source_path(kFixture)));
}

}  // namespace
}  // namespace mvdc::design
