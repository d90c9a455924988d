#include "tools/cli/cli_common.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/graph_builder.h"
#include "framework/overrides.h"
#include "layers/builtins.h"
#include "runner/atomic_file.h"
#include "scenario/scenario_root.h"

namespace mvdc::cli {

std::atomic<bool> g_cancel{false};

bool is_scenario(const std::string& file) { return sim::is_scenario_root(load_yaml_file(file)); }

bool is_design_spec(const std::string& file) {
  const ConfigNode root = load_yaml_file(file);
  return root.is_map() && root.find("requirements") && !sim::is_scenario_root(root);
}

void report_warnings(const std::vector<Diagnostic>& warnings, bool werror) {
  if (werror && !warnings.empty()) {
    std::vector<Diagnostic> errors = warnings;
    for (auto& e : errors) e.warning = false;
    throw ConfigError(std::move(errors));
  }
  for (const auto& w : warnings) std::cerr << w.to_string() << '\n';
}

void throw_file_error(const std::string& file, const std::string& message) {
  throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(file), 0, 0}, "", message}});
}

void PluginFlags::add_to(CLI::App* command, bool inspection) {
  command->add_option("--trust", trust, "load plugins given by path from this directory too (repeatable)");
  command->add_flag("--trust-graph-dir", trust_graph_dir,
                    "load plugins given by path from the graph file's own directory too");
  if (inspection) {
    command->add_flag("--no-plugins", no_plugins,
                      "load no plugin library; check everything else and note the types of plugins");
  }
}

PluginPolicy PluginFlags::policy() const {
  PluginPolicy p = PluginPolicy::from_environment();
  p.trusted_dirs.insert(p.trusted_dirs.end(), trust.begin(), trust.end());
  p.trust_graph_dir = trust_graph_dir;
  p.load = !no_plugins;
  return p;
}

void LogGraphOptions::add_to(CLI::App* command, const std::string& log_help, bool graph_required,
                             const std::string& graph_help) {
  command->add_option("log", log, log_help)->required();
  auto* g = command->add_option("--graph", graph, graph_help);
  if (graph_required) g->required();
  command->add_option("--case", cases, "the scenario's case whose controller to use (one)");
  command->add_option("--set", sets, "override PATH=VALUE in the graph or scenario file (repeatable)");
}

std::shared_ptr<const Graph> load_graph_with_sets(const std::string& file, const std::vector<std::string>& sets,
                                                  std::vector<Diagnostic>* warnings) {
  return load_graph_file_with_sets(file, sets, builtin_registry(), default_plugin_policy(), warnings);
}

void check_writable(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output directory '{}': {}", dir, ec.message()));
  sim::AtomicFile probe((std::filesystem::path(dir) / ".write-test").string());
}

std::string types_not_loaded(std::size_t n) { return fmt::format("{} type{}", n, n == 1 ? "" : "s"); }

std::string warning_count(const std::vector<Diagnostic>& warnings) {
  return warnings.empty() ? std::string()
                          : fmt::format(", {} warning{}", warnings.size(), warnings.size() == 1 ? "" : "s");
}

}  // namespace mvdc::cli
