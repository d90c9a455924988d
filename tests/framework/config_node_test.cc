// ConfigNode and the strict readers: 1-based marks, key paths, duplicate and unknown keys with a
// suggestion, and the typed scalar readers.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/config_node.h"

namespace mvdc {
namespace {

TEST(ConfigNode, MarksAreOneBasedAndCarryTheFileName) {
  const ConfigNode root = load_yaml_string("a: 1\nb:\n  c: [x, y]\n", "f.yaml");
  const auto b = root.find("b");
  ASSERT_TRUE(b);
  const auto c = b->find("c");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->path(), "b.c");
  EXPECT_EQ(c->mark().to_string(), "f.yaml:3:6");
  EXPECT_EQ(c->at(1).path(), "b.c[1]");
  EXPECT_EQ(c->at(1).mark().to_string(), "f.yaml:3:10");
  EXPECT_EQ(root.find("a")->mark().to_string(), "f.yaml:1:4");
  EXPECT_FALSE(root.find("missing"));
}

TEST(ConfigNode, EmptyValueUsesItsKeyPosition) {
  const ConfigNode root = load_yaml_string("key:\nother: 2\n", "f.yaml");
  const auto v = root.find("key");
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->is_null());
  EXPECT_EQ(v->mark().to_string(), "f.yaml:1:1");
  EXPECT_EQ(v->describe(), "nothing");
}

TEST(ConfigNode, SyntaxErrorIsAConfigErrorWithPosition) {
  try {
    load_yaml_string("a: [1, 2\n", "f.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_GT(e.diagnostics()[0].mark.line, 0);
    EXPECT_NE(std::string(e.what()).find("f.yaml:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("YAML syntax"), std::string::npos);
  }
}

TEST(MappingReader, DuplicateAndUnknownKeys) {
  const ConfigNode root = load_yaml_string("stiffness: 1\nstifness: 2\nstiffness: 3\n", "f.yaml");
  Diagnostics d;
  MappingReader r(root, d);
  ASSERT_TRUE(r.ok());
  const auto s = r.take("stiffness");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->text(), "1") << "the first value wins";
  r.allow("mass");
  r.finish();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.list()[0].to_string(),
            "f.yaml:3:1: error: stiffness: duplicate key 'stiffness' (first defined at line 1)");
  EXPECT_EQ(
      d.list()[1].to_string(),
      "f.yaml:2:1: error: stifness: unknown key 'stifness' (did you mean 'stiffness'?); valid keys: mass, stiffness");
}

TEST(MappingReader, RequireReportsAtTheMapping) {
  const ConfigNode root = load_yaml_string("x:\n  a: 1\n", "f.yaml");
  Diagnostics d;
  MappingReader r(*root.find("x"), d);
  EXPECT_FALSE(r.require("type", "a node type"));
  EXPECT_EQ(d.to_string(), "f.yaml:2:3: error: x.type: missing required key (a node type)\n");
  Diagnostics d2;
  MappingReader not_map(*root.find("x")->find("a"), d2);
  EXPECT_FALSE(not_map.ok());
  EXPECT_EQ(d2.to_string(), "f.yaml:2:6: error: x.a: expected a mapping, found '1'\n");
}

TEST(Readers, Numbers) {
  const ConfigNode root = load_yaml_string("a: 1.5e3\nb: true\nc: .inf\nd: .NaN\ne: abc\nf: [1]\n", "f.yaml");
  Diagnostics d;
  EXPECT_EQ(read_number(*root.find("a"), d), 1500.0);
  EXPECT_FALSE(read_number(*root.find("b"), d));
  EXPECT_FALSE(read_number(*root.find("c"), d));
  EXPECT_FALSE(read_number(*root.find("d"), d));
  EXPECT_FALSE(read_number(*root.find("e"), d));
  EXPECT_FALSE(read_number(*root.find("f"), d));
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d.list()[0].message, "expected a number, found 'true'");
  EXPECT_EQ(d.list()[1].message, "expected a finite number, found '.inf'");
  EXPECT_EQ(d.list()[2].message, "expected a finite number, found '.NaN'");
  EXPECT_EQ(d.list()[3].message, "expected a number, found 'abc'");
  EXPECT_EQ(d.list()[4].message, "expected a number, found a list of 1");
}

TEST(Readers, IntegersBoolsStrings) {
  const ConfigNode root =
      load_yaml_string("i: 7\nj: 7.5\nb: false\nc: maybe\ns: name\nl: [a, b]\nm: {k: v}\n", "f.yaml");
  Diagnostics d;
  EXPECT_EQ(read_integer(*root.find("i"), d), 7);
  EXPECT_FALSE(read_integer(*root.find("j"), d));
  EXPECT_EQ(read_bool(*root.find("b"), d), false);
  EXPECT_FALSE(read_bool(*root.find("c"), d));
  EXPECT_EQ(read_string(*root.find("s"), d), "name");
  EXPECT_EQ(read_string_list(*root.find("l"), d), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(read_string_list(*root.find("m"), d));
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(d.list()[2].message, "expected a list of names, found a mapping");
}

TEST(Names, ClosestAndJoin) {
  const std::vector<std::string> keys = {"mass", "stiffness", "damping", "damping_ratio"};
  EXPECT_EQ(closest_name("stifness", keys), "stiffness");
  EXPECT_EQ(closest_name("dampin", keys), "damping");
  EXPECT_EQ(closest_name("velocity", keys), "");
  EXPECT_EQ(join_names(keys), "mass, stiffness, damping, damping_ratio");
  EXPECT_EQ(join_names({}), "");
}

}  // namespace
}  // namespace mvdc
