// Which libraries a graph's `plugins:` may load (framework/plugin_policy.h): names from the search
// path, paths from trusted directories only, every link followed before the check, and no library
// at all with a policy that loads none. Each test passes its own policy, whatever the environment.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/plugin_policy.h"
#include "layers/builtins.h"

namespace {

namespace fs = std::filesystem;
using mvdc::ConfigError;
using mvdc::PluginPolicy;

const fs::path kGood = fs::canonical(GOOD_PLUGIN_PATH);

// A unique temporary directory (resolved), removed with the object.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "mvdc-trust-test.XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    path = fs::canonical(templ);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// One axis, one plugin entry (line 2, column 11), a node whose force is the good plugin's
// `constant_force` (its type at line 8, column 29).
std::string graph_naming(const std::string& entry, const std::string& stiffness = "1000") {
  return "axes: [z]\n"
         "plugins: [\"" +
         entry +
         "\"]\n"
         "nodes:\n"
         "  target: {type: target, position: 0}\n"
         "  object:\n"
         "    type: virtual_dynamics\n"
         "    reference: target\n"
         "    virtual_forces: [{type: constant_force, value: 4}]\n"
         "    mass: 2\n"
         "    stiffness: 0\n"
         "    damping: 0\n"
         "  impedance: {type: impedance, reference: object, stiffness: " +
         stiffness + "}\n";
}

// The first error of loading `text` with `policy` (which must fail): the plugin's (a plugin
// refused also leaves its types unknown, the next errors).
std::string load_error(const std::string& text, const PluginPolicy& policy, const std::string& base_dir = ".") {
  try {
    mvdc::load_graph_string(text, mvdc::builtin_registry(), "g.yaml", base_dir, policy);
  } catch (const ConfigError& e) {
    return e.diagnostics().front().to_string();
  }
  ADD_FAILURE() << "the graph loaded:\n" << text;
  return {};
}

PluginPolicy trusting(const std::vector<std::string>& dirs) {
  PluginPolicy policy;
  policy.trusted_dirs = dirs;
  return policy;
}

std::string how_to_trust(const fs::path& dir) {
  return "; to load it, trust its directory: --trust " + dir.string() + " or MVDC_TRUSTED_DIRS=" + dir.string() +
         " (the graph's own directory: --trust-graph-dir)";
}

// Sets an environment variable for the life of the object, then restores it.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> before;
  ScopedEnv(std::string n, const char* value) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) before = v;
    if (value) setenv(name.c_str(), value, 1);
    else unsetenv(name.c_str());
  }
  ~ScopedEnv() {
    if (before) setenv(name.c_str(), before->c_str(), 1);
    else unsetenv(name.c_str());
  }
};

TEST(PluginTrust, EntriesWithoutASlashOrSoSuffixAreNames) {
  EXPECT_TRUE(mvdc::is_plugin_name("deadband_external_force"));
  EXPECT_TRUE(mvdc::is_plugin_name("my.plugin"));
  EXPECT_FALSE(mvdc::is_plugin_name("deadband_external_force.so"));
  EXPECT_FALSE(mvdc::is_plugin_name("plugins/deadband_external_force"));
  EXPECT_FALSE(mvdc::is_plugin_name("/abs/x.so"));
}

TEST(PluginTrust, ThePolicyOfTheEnvironment) {
  ScopedEnv path("MVDC_PLUGIN_PATH", "/a/plugins::/b/plugins:");
  ScopedEnv trusted("MVDC_TRUSTED_DIRS", "/c");
  const PluginPolicy policy = PluginPolicy::from_environment();
  EXPECT_TRUE(policy.load);
  EXPECT_FALSE(policy.trust_graph_dir);
  EXPECT_EQ(policy.search_path, (std::vector<std::string>{"/a/plugins", "/b/plugins", mvdc::installed_plugin_dir()}));
  EXPECT_EQ(policy.trusted_dirs, std::vector<std::string>{"/c"});
  EXPECT_TRUE(mvdc::installed_plugin_dir().ends_with("/mvdc/plugins")) << mvdc::installed_plugin_dir();
}

TEST(PluginTrust, NothingTrustedWithoutTheEnvironment) {
  ScopedEnv path("MVDC_PLUGIN_PATH", nullptr);
  ScopedEnv trusted("MVDC_TRUSTED_DIRS", nullptr);
  const PluginPolicy policy = PluginPolicy::from_environment();
  EXPECT_EQ(policy.search_path, std::vector<std::string>{mvdc::installed_plugin_dir()});
  EXPECT_TRUE(policy.trusted_dirs.empty());
}

TEST(PluginTrust, APathOutsideEveryTrustedDirectoryIsRefused) {
  EXPECT_EQ(load_error(graph_naming(kGood.string()), PluginPolicy{}),
            "g.yaml:2:11: error: plugins[0]: plugin '" + kGood.string() + "' is not in a trusted directory" +
                how_to_trust(kGood.parent_path()));
}

TEST(PluginTrust, ARelativePathOutsideIsRefusedAsResolvedFromTheGraph) {
  const std::string base = kGood.parent_path().parent_path().string();
  EXPECT_EQ(load_error(graph_naming("test_plugins/../test_plugins/good_plugin.so"), PluginPolicy{}, base),
            "g.yaml:2:11: error: plugins[0]: plugin '" + kGood.string() + "' is not in a trusted directory" +
                how_to_trust(kGood.parent_path()));
}

TEST(PluginTrust, APathInATrustedDirectoryOrBelowLoads) {
  for (const fs::path& dir : {kGood.parent_path(), kGood.parent_path().parent_path()}) {
    auto graph = mvdc::load_graph_string(graph_naming(kGood.string()), mvdc::builtin_registry(), "g.yaml", ".",
                                         trusting({dir.string()}));
    EXPECT_EQ(mvdc::plugin_files(graph->registry()), std::vector<std::string>{kGood.string()});
    EXPECT_EQ(graph->registry().find_virtual_force_type("constant_force")->origin, "plugin " + kGood.string());
  }
}

TEST(PluginTrust, ADirectoryThatOnlySharesAPrefixIsNotTrusted) {
  // ".../test_plugins" is trusted, ".../test_plugins_evil" is not
  TempDir dir;
  fs::create_directories(dir.path / "plugins");
  fs::create_directories(dir.path / "plugins_evil");
  fs::copy_file(kGood, dir.path / "plugins_evil" / "good_plugin.so");
  const fs::path file = dir.path / "plugins_evil" / "good_plugin.so";
  EXPECT_EQ(load_error(graph_naming(file.string()), trusting({(dir.path / "plugins").string()})),
            "g.yaml:2:11: error: plugins[0]: plugin '" + file.string() + "' is not in a trusted directory" +
                how_to_trust(file.parent_path()));
}

TEST(PluginTrust, TheGraphsOwnDirectoryOnlyWhenAskedFor) {
  TempDir dir;
  fs::copy_file(kGood, dir.path / "good_plugin.so");
  const fs::path file = dir.path / "g.yaml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  const std::string text = graph_naming("good_plugin.so");
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  try {
    mvdc::load_graph_file(file.string(), mvdc::builtin_registry(), PluginPolicy{});
    ADD_FAILURE() << "loaded from an untrusted graph directory";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics().front().to_string(), file.string() + ":2:11: error: plugins[0]: plugin '" +
                                                       (dir.path / "good_plugin.so").string() +
                                                       "' is not in a trusted directory" + how_to_trust(dir.path));
  }
  PluginPolicy policy;
  policy.trust_graph_dir = true;
  auto graph = mvdc::load_graph_file(file.string(), mvdc::builtin_registry(), policy);
  EXPECT_EQ(mvdc::plugin_files(graph->registry()), std::vector<std::string>{(dir.path / "good_plugin.so").string()});
}

TEST(PluginTrust, ALinkOutOfATrustedDirectoryIsRefused) {
  TempDir trusted, elsewhere;
  fs::copy_file(kGood, elsewhere.path / "good_plugin.so");
  fs::create_symlink(elsewhere.path / "good_plugin.so", trusted.path / "good_plugin.so");
  const fs::path link = trusted.path / "good_plugin.so";
  EXPECT_EQ(load_error(graph_naming(link.string()), trusting({trusted.path.string()})),
            "g.yaml:2:11: error: plugins[0]: plugin '" + link.string() + "' resolves to '" +
                (elsewhere.path / "good_plugin.so").string() + "', which is not in a trusted directory" +
                how_to_trust(elsewhere.path));
  // a linked directory is followed the same way
  fs::create_directory_symlink(elsewhere.path, trusted.path / "sub");
  const fs::path through = trusted.path / "sub" / "good_plugin.so";
  EXPECT_EQ(load_error(graph_naming(through.string()), trusting({trusted.path.string()})),
            "g.yaml:2:11: error: plugins[0]: plugin '" + through.string() + "' resolves to '" +
                (elsewhere.path / "good_plugin.so").string() + "', which is not in a trusted directory" +
                how_to_trust(elsewhere.path));
}

TEST(PluginTrust, ALinkWithinTrustedDirectoriesLoadsItsTarget) {
  TempDir trusted;
  fs::create_symlink(kGood, trusted.path / "alias.so");
  auto graph = mvdc::load_graph_string(graph_naming((trusted.path / "alias.so").string()), mvdc::builtin_registry(),
                                       "g.yaml", ".", trusting({trusted.path.string(), kGood.parent_path().string()}));
  EXPECT_EQ(mvdc::plugin_files(graph->registry()), std::vector<std::string>{kGood.string()});
}

TEST(PluginTrust, ANameIsFoundInTheFirstSearchDirectoryThatHasIt) {
  TempDir first;
  PluginPolicy policy;
  policy.search_path = {"/nonexistent/plugins", first.path.string(), kGood.parent_path().string()};
  auto graph = mvdc::load_graph_string(graph_naming("good_plugin"), mvdc::builtin_registry(), "g.yaml", ".", policy);
  EXPECT_EQ(mvdc::plugin_files(graph->registry()), std::vector<std::string>{kGood.string()});
  // the listing names the file
  const std::string text = mvdc::graph_to_text(*graph);
  EXPECT_EQ(text.substr(0, text.find("evaluation order:")),
            "graph g.yaml\naxes: [z]\ncontrol_period: 0.001 s\nplugin: " + kGood.string() + "\n");
}

TEST(PluginTrust, ANameNotInTheSearchPath) {
  PluginPolicy policy;
  policy.search_path = {"/nonexistent/a", "/nonexistent/b"};
  EXPECT_EQ(load_error(graph_naming("good_plugin"), policy),
            "g.yaml:2:11: error: plugins[0]: plugin 'good_plugin' not found: no good_plugin.so in the plugin search "
            "path (/nonexistent/a:/nonexistent/b); add the directory that holds it to MVDC_PLUGIN_PATH");
}

TEST(PluginTrust, ANameLinkedOutOfTheSearchPathIsRefused) {
  TempDir search, elsewhere;
  fs::copy_file(kGood, elsewhere.path / "good_plugin.so");
  fs::create_symlink(elsewhere.path / "good_plugin.so", search.path / "good_plugin.so");
  PluginPolicy policy;
  policy.search_path = {search.path.string()};
  EXPECT_EQ(load_error(graph_naming("good_plugin"), policy),
            "g.yaml:2:11: error: plugins[0]: plugin '" + (search.path / "good_plugin.so").string() + "' resolves to '" +
                (elsewhere.path / "good_plugin.so").string() + "', which is not in a trusted directory" +
                how_to_trust(elsewhere.path));
}

TEST(PluginTrust, AMissingFileIsReportedBeforeTrust) {
  EXPECT_EQ(load_error(graph_naming("/nonexistent/x.so"), PluginPolicy{}),
            "g.yaml:2:11: error: plugins[0]: plugin file '/nonexistent/x.so' does not exist");
}

// ---- a policy that loads nothing (--no-plugins) ------------------------------------------------

PluginPolicy no_plugins() {
  PluginPolicy policy;
  policy.load = false;
  return policy;
}

TEST(NoPlugins, PluginTypesAreWarnedAboutAndNothingIsBuilt) {
  // the entry names a file that does not exist: not even its existence is looked at
  mvdc::Diagnostics d;
  auto graph = mvdc::build_graph(mvdc::load_yaml_string(graph_naming("/nonexistent/x.so"), "g.yaml"), ".",
                                 mvdc::builtin_registry(), d, no_plugins());
  EXPECT_EQ(graph, nullptr);
  EXPECT_TRUE(d.empty()) << d.to_string();
  ASSERT_EQ(d.warnings().size(), 1U);
  EXPECT_EQ(
      d.warnings()[0].to_string(),
      "g.yaml:8:29: warning: nodes.object.virtual_forces[0].type: virtual force type 'constant_force' is provided "
      "by plugin /nonexistent/x.so, not loaded");
}

TEST(NoPlugins, EverythingElseIsStillChecked) {
  mvdc::Diagnostics d;
  auto graph = mvdc::build_graph(mvdc::load_yaml_string(graph_naming("good_plugin", "-1"), "g.yaml"), ".",
                                 mvdc::builtin_registry(), d, no_plugins());
  EXPECT_EQ(graph, nullptr);
  EXPECT_EQ(d.to_string(), "g.yaml:12:62: error: nodes.impedance.stiffness: must be non-negative, found -1\n");
  EXPECT_EQ(d.warnings().size(), 1U);
}

TEST(NoPlugins, ANodeTypeOfOneOfSeveralPlugins) {
  const std::string text =
      "axes: [z]\n"
      "plugins: [a, b.so]\n"
      "nodes:\n"
      "  source: {type: goal_source, anything: 1}\n"
      "  impedance: {type: impedance, reference: sourse, stiffness: 1}\n";
  mvdc::Diagnostics d;
  auto graph =
      mvdc::build_graph(mvdc::load_yaml_string(text, "g.yaml"), ".", mvdc::builtin_registry(), d, no_plugins());
  EXPECT_EQ(graph, nullptr);
  ASSERT_EQ(d.warnings().size(), 1U);
  EXPECT_EQ(
      d.warnings()[0].to_string(),
      "g.yaml:4:18: warning: nodes.source.type: node type 'goal_source' is provided by one of the plugins a, b.so, "
      "not loaded");
  // the plugin node's own keys are the plugin's to check; references to it still resolve
  EXPECT_EQ(d.to_string(),
            "g.yaml:5:43: error: nodes.impedance.reference: unknown node 'sourse' (did you mean 'source'?); nodes: "
            "source, impedance\n");
}

TEST(NoPlugins, AGraphUsingNoPluginTypeIsBuilt) {
  const std::string text =
      "axes: [z]\n"
      "plugins: [/nonexistent/x.so]\n"
      "nodes:\n"
      "  target: {type: target, position: 0}\n"
      "  impedance: {type: impedance, reference: target, stiffness: 1}\n";
  auto graph = mvdc::load_graph_string(text, mvdc::builtin_registry(), "g.yaml", ".", no_plugins());
  ASSERT_NE(graph, nullptr);
  EXPECT_TRUE(mvdc::plugin_files(graph->registry()).empty());
}

TEST(NoPlugins, WithoutPluginsAnUnknownTypeIsStillAnError) {
  const std::string text =
      "axes: [z]\n"
      "nodes:\n"
      "  source: {type: goal_source}\n"
      "  impedance: {type: impedance, reference: source, stiffness: 1}\n";
  EXPECT_NE(
      load_error(text, no_plugins()).find("g.yaml:3:18: error: nodes.source.type: unknown node type 'goal_source'"),
      std::string::npos);
}

}  // namespace
