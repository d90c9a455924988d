// The declared log columns (framework/log_schema.h): the names each family forms, and
// docs/scenarios.md's column tables generated from them.
#include "framework/log_schema.h"

#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

namespace mvdc::log_schema {
namespace {

TEST(LogSchema, FamiliesFormTheTraceNames) {
  const std::vector<std::string> axes = {"x", "z"};
  const Shape shape{.axes = &axes, .joints = 2, .channels = 2};
  EXPECT_EQ(names(kT, shape), (std::vector<std::string>{"t"}));
  EXPECT_EQ(names(kEe, shape), (std::vector<std::string>{"ee.x", "ee.z"}));
  EXPECT_EQ(names(kTau, shape), (std::vector<std::string>{"tau.1", "tau.2"}));
  EXPECT_EQ(names(kJ, shape), (std::vector<std::string>{"J.x.1", "J.x.2", "J.z.1", "J.z.2"}));
  EXPECT_EQ(names(kWrench, shape),
            (std::vector<std::string>{"wrench.fx", "wrench.fy", "wrench.fz", "wrench.tx", "wrench.ty", "wrench.tz"}));
  EXPECT_EQ(names(kOrientation, shape),
            (std::vector<std::string>{"orientation.w", "orientation.x", "orientation.y", "orientation.z"}));
  EXPECT_EQ(names(kJAngular, {.joints = 1}),
            (std::vector<std::string>{"J_angular.x.1", "J_angular.y.1", "J_angular.z.1"}));
  EXPECT_EQ(names(kProximity, shape), (std::vector<std::string>{"proximity.0", "proximity.1"}));
  EXPECT_TRUE(names(kNodePosition, shape).empty());  // the graph names them
}

TEST(LogSchema, EachFamilyIsDeclaredOnceWithADescription) {
  // once per name and components: `f_ext.<axis>` (the force) and `f_ext.<rx|ry|rz>` (a disc's
  // moment) share their name, as the two halves of the contact wrench
  std::set<std::string> seen;
  for (const Family* f : families()) {
    std::string key(f->name);
    for (std::string_view c : f->components) key += "|" + std::string(c);
    EXPECT_TRUE(seen.insert(key).second) << key;
    EXPECT_FALSE(f->description.empty()) << f->name;
  }
  EXPECT_EQ(seen.size(), 32u);
  EXPECT_EQ(names(kFExtMoment, {}), (std::vector<std::string>{"f_ext.rx", "f_ext.ry", "f_ext.rz"}));
}

TEST(LogSchema, ScenariosDocTablesAreGeneratedFromTheDeclaration) {
  std::ifstream in(std::string(MVDC_SOURCE_DIR) + "/docs/scenarios.md", std::ios::binary);
  ASSERT_TRUE(in);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(page, with_generated_tables(page))
      << "regenerate: mvdc_print_log_columns docs/scenarios.md > new && mv new docs/scenarios.md";
  EXPECT_NE(page.find("| `tau.<j>` | N·m | always |"), std::string::npos);
  EXPECT_NE(page.find("| `q_cmd.<j>` | rad | only with a position graph"), std::string::npos);
}

TEST(LogSchema, AMissingMarkerIsAnError) {
  EXPECT_THROW(with_generated_tables("# no tables\n"), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::log_schema
