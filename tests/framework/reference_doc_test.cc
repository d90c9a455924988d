// docs/yaml-reference.md is generated (`mvdc reference > docs/yaml-reference.md`, or the
// mvdc_print_reference helper of this directory); it must equal the generator's output.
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
  EXPECT_EQ(text.str(), yaml_reference_markdown(builtin_registry()))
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
}

}  // namespace
}  // namespace mvdc
