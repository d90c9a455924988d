// docs/yaml-reference.md is generated (`mvdc reference > docs/yaml-reference.md`); its graph part,
// which framework/ generates alone (the mvdc_print_reference helper of this directory), must be
// its beginning. tests/runner/declarations_test.cc checks the whole file, scenario part included.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "framework/reference_doc.h"
#include "layers/builtins.h"

namespace mvdc {
namespace {

TEST(ReferenceDoc, CommittedFileIsCurrent) {
  const std::string path = std::string(MVDC_SOURCE_DIR) + "/docs/yaml-reference.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << path;
  std::ostringstream text;
  text << in.rdbuf();
  const std::string graph_part = yaml_reference_markdown(builtin_registry());
  EXPECT_EQ(text.str().substr(0, graph_part.size()), graph_part)
      << "regenerate: mvdc reference > docs/yaml-reference.md";
}

TEST(ReferenceDoc, ListsEveryTypeAndKey) {
  const Registry r = builtin_registry();
  const std::string doc = yaml_reference_markdown(r);
  for (const auto& t : r.node_types()) {
    EXPECT_NE(doc.find("### `" + t->name + "`"), std::string::npos) << t->name;
    for (const auto& p : t->params) EXPECT_NE(doc.find("| `" + p.name + "` |"), std::string::npos) << p.name;
  }
  for (const auto& t : r.virtual_force_types()) {
    EXPECT_NE(doc.find("### `" + t->name + "`"), std::string::npos) << t->name;
    for (const auto& p : t->params) EXPECT_NE(doc.find("| `" + p.name + "` |"), std::string::npos) << p.name;
  }
  EXPECT_NE(doc.find("| `integrator` | one of semi_implicit_euler, exact |"), std::string::npos);
  // the graph's own keys and safety: are declared like the types' parameters
  EXPECT_NE(doc.find("| `control_period` | number | s | 0.001 |"), std::string::npos);
  EXPECT_NE(doc.find("### `safety`"), std::string::npos);
  EXPECT_NE(doc.find("| `max_torque_rate` | number | N*m/s | none |"), std::string::npos);
}

}  // namespace
}  // namespace mvdc
