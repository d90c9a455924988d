// The registry: every built-in type is registered explicitly (layers/builtins.cc), a name cannot
// be registered twice, and the graph builder builds with the registry it is given (a copy).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/config_node.h"
#include "framework/graph_builder.h"
#include "framework/registry.h"
#include "layers/builtins.h"

namespace mvdc {
namespace {

TEST(Registry, EveryBuiltinIsRegistered) {
  const Registry r = builtin_registry();
  EXPECT_EQ(r.node_type_names(), (std::vector<std::string>{"target", "trajectory", "virtual_dynamics", "impedance",
                                                           "joint_position_command"}));
  EXPECT_EQ(r.virtual_force_type_names(),
            (std::vector<std::string>{"delayed_external_force", "force_error_integral", "proximity"}));
  ASSERT_NE(r.find_node_type("target"), nullptr);
  EXPECT_EQ(r.find_node_type("target")->role, NodeRole::kSource);
  ASSERT_NE(r.find_node_type("virtual_dynamics"), nullptr);
  EXPECT_EQ(r.find_node_type("virtual_dynamics")->role, NodeRole::kVirtual);
  ASSERT_NE(r.find_node_type("impedance"), nullptr);
  EXPECT_EQ(r.find_node_type("impedance")->role, NodeRole::kCommand);
  for (const char* name : {"delayed_external_force", "force_error_integral", "proximity"}) {
    const VirtualForceType* t = r.find_virtual_force_type(name);
    ASSERT_NE(t, nullptr) << name;
    EXPECT_EQ(t->origin, "built-in");
    EXPECT_TRUE(static_cast<bool>(t->make)) << name;
    EXPECT_FALSE(t->summary.empty()) << name;
  }
  for (const auto& t : r.node_types()) {
    EXPECT_EQ(t->origin, "built-in");
    EXPECT_TRUE(static_cast<bool>(t->make)) << t->name;
  }
  EXPECT_EQ(r.find_node_type("proximity"), nullptr) << "node and force names live apart";
  EXPECT_EQ(r.find_virtual_force_type("target"), nullptr);
}

TEST(Registry, DuplicateNodeTypeThrows) {
  Registry r = builtin_registry();
  NodeType t;
  t.name = "virtual_dynamics";
  try {
    r.add_node_type(t);
    FAIL() << "expected DuplicateTypeError";
  } catch (const DuplicateTypeError& e) {
    EXPECT_STREQ(e.what(), "node type 'virtual_dynamics' is already registered (by built-in)");
  }
  EXPECT_EQ(r.node_types().size(), 5u);
}

TEST(Registry, DuplicateVirtualForceTypeNamesTheFirstOrigin) {
  Registry r;
  r.set_origin("plugins/libfirst.so");
  VirtualForceType t;
  t.name = "spring";
  r.add_virtual_force_type(t);
  r.set_origin("plugins/libsecond.so");
  EXPECT_THROW(r.add_virtual_force_type(t), DuplicateTypeError);
  try {
    r.add_virtual_force_type(t);
  } catch (const std::invalid_argument& e) {  // DuplicateTypeError is an invalid_argument
    EXPECT_STREQ(e.what(), "virtual force type 'spring' is already registered (by plugins/libfirst.so)");
  }
  EXPECT_EQ(r.find_virtual_force_type("spring")->origin, "plugins/libfirst.so");
  // registering the built-ins into a registry that has them already fails the same way
  Registry twice = builtin_registry();
  EXPECT_THROW(register_builtins(twice), DuplicateTypeError);
}

TEST(Registry, ACopyHoldsEveryTypeAndGrowsApart) {
  Registry copy = builtin_registry();
  VirtualForceType t;
  t.name = "spring";
  copy.add_virtual_force_type(t);
  EXPECT_EQ(copy.virtual_force_type_names().size(), 4u);
  EXPECT_EQ(builtin_registry().virtual_force_type_names().size(), 3u);
  EXPECT_EQ(builtin_registry().find_virtual_force_type("spring"), nullptr);
  ASSERT_NE(copy.find_node_type("impedance"), nullptr);
  EXPECT_NE(copy.find_node_type("impedance"), builtin_registry().find_node_type("impedance")) << "a deep copy";
  EXPECT_EQ(copy.find_node_type("impedance")->params.size(),
            builtin_registry().find_node_type("impedance")->params.size());
}

constexpr const char* kOneImpedance = R"(axes: [z]
nodes:
  target: {type: target, position: [0]}
  impedance: {type: impedance, reference: target, stiffness: 100, damping: 20}
)";

TEST(Registry, TheBuilderKnowsOnlyTheTypesItIsGiven) {
  // an empty registry: the core knows no type by name
  Diagnostics none;
  EXPECT_EQ(build_graph(load_yaml_string(kOneImpedance, "g.yaml"), ".", Registry(), none), nullptr);
  ASSERT_EQ(none.size(), 2u);
  EXPECT_EQ(none.to_string(),
            "g.yaml:3:18: error: nodes.target.type: unknown node type 'target' (no node types are registered)\n"
            "g.yaml:4:21: error: nodes.impedance.type: unknown node type 'impedance' (no node types are registered)\n");
  // the built-ins: it builds, and the graph holds a registry of its own
  auto graph = load_graph_string(kOneImpedance, builtin_registry(), "g.yaml");
  ASSERT_NE(graph, nullptr);
  EXPECT_EQ(graph->nodes().size(), 2u);
  EXPECT_NE(&graph->registry(), &builtin_registry());
  EXPECT_EQ(graph->registry().node_type_names(), builtin_registry().node_type_names());
}

// A factory that returns null without saying why (a plugin's defect) is an error at its entry's
// `type`: no node or force drops out of the graph unnoticed.
TEST(Registry, AFactoryThatMakesNothingSilentlyIsAnErrorAtItsType) {
  Registry r = builtin_registry();
  NodeType silent;
  silent.name = "silent";
  silent.role = NodeRole::kCommand;
  silent.make = [](const BuildContext&) { return std::unique_ptr<Node>(); };
  r.add_node_type(silent);
  VirtualForceType quiet;
  quiet.name = "quiet";
  quiet.make = [](const BuildContext&) { return std::unique_ptr<VirtualForce>(); };
  r.add_virtual_force_type(quiet);
  constexpr const char* kText = R"(axes: [z]
nodes:
  target: {type: target, position: [0]}
  layer:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 100
    damping_ratio: 1
    virtual_forces:
      - {type: quiet}
  silent: {type: silent, reference: layer}
)";
  Diagnostics d;
  EXPECT_EQ(build_graph(load_yaml_string(kText, "g.yaml"), ".", r, d), nullptr);
  EXPECT_EQ(
      d.to_string(),
      "g.yaml:11:16: error: nodes.layer.virtual_forces[0].type: the virtual force type 'quiet' made nothing and "
      "reported no error (a defect of its factory)\n"
      "g.yaml:12:18: error: nodes.silent.type: the node type 'silent' made nothing and reported no error (a defect "
      "of its factory)\n");
}

// ... also in a graph that has other errors (its types are only checked, nothing is built): the
// silent factory is reported with them, at its entry's `type`.
TEST(Registry, AFactoryThatMakesNothingSilentlyIsReportedBesideOtherErrors) {
  Registry r = builtin_registry();
  NodeType silent;
  silent.name = "silent";
  silent.role = NodeRole::kCommand;
  silent.make = [](const BuildContext&) { return std::unique_ptr<Node>(); };
  r.add_node_type(silent);
  constexpr const char* kText = R"(axes: [z]
nodes:
  target: {type: target, position: [0], colour: red}
  silent: {type: silent, reference: target}
)";
  Diagnostics d;
  EXPECT_EQ(build_graph(load_yaml_string(kText, "g.yaml"), ".", r, d), nullptr);
  EXPECT_EQ(
      d.to_string(),
      "g.yaml:3:41: error: nodes.target.colour: unknown key 'colour'; valid keys: axes, position, reference, "
      "type\n"
      "g.yaml:4:18: error: nodes.silent.type: the node type 'silent' made nothing and reported no error (a defect "
      "of its factory)\n");
}

}  // namespace
}  // namespace mvdc
