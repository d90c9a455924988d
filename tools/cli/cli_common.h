// What the subcommands of the mvdc tool share: exit statuses, the SIGINT flag, the plugin flags,
// the log-and-graph options, warnings on stderr, and graph files with --set overrides.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/diagnostics.h"
#include "framework/graph.h"
#include "framework/plugin_policy.h"

namespace mvdc::cli {

constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

/// Set by SIGINT: the running command stops at its next check (finished cases are kept whole).
extern std::atomic<bool> g_cancel;

/// Whether the YAML file is a scenario (scenario/scenario_root.h) rather than a graph file.
bool is_scenario(const std::string& file);

/// A design spec (docs/design.md) has `requirements:`, which no graph or scenario has.
bool is_design_spec(const std::string& file);

/// Prints the warnings on stderr (`FILE:LINE:COL: warning: ...`), or with --werror throws them as
/// errors (exit status 2, nothing run or written).
void report_warnings(const std::vector<Diagnostic>& warnings, bool werror);

/// A ConfigError located at the file itself (no line), with this message.
[[noreturn]] void throw_file_error(const std::string& file, const std::string& message);

/// The plugin flags of every command that reads graphs (docs/plugins.md, "Trust").
struct PluginFlags {
  std::vector<std::string> trust;  // --trust DIR
  bool trust_graph_dir = false;
  bool no_plugins = false;

  void add_to(CLI::App* command, bool inspection);
  /// The environment's policy (MVDC_PLUGIN_PATH, MVDC_TRUSTED_DIRS) with these flags.
  PluginPolicy policy() const;
};

/// The log and graph options of the commands that drive a graph from a recorded log (replay,
/// identify-tool, check-signs): LOG, --graph (a graph file or a scenario), --case, --set.
struct LogGraphOptions {
  std::string log;
  std::string graph;
  std::vector<std::string> sets;
  std::vector<std::string> cases;

  void add_to(CLI::App* command, const std::string& log_help, bool graph_required, const std::string& graph_help);
};

/// A graph file with --set PATH=VALUE overrides applied (framework/graph_builder.h).
std::shared_ptr<const Graph> load_graph_with_sets(const std::string& file, const std::vector<std::string>& sets,
                                                  std::vector<Diagnostic>* warnings = nullptr);

/// "1 type" / "2 types" of plugins not loaded.
std::string types_not_loaded(std::size_t n);

/// Fails early, before any run, when the output directory cannot be written.
void check_writable(const std::string& dir);

/// ", 2 warnings" (nothing without warnings).
std::string warning_count(const std::vector<Diagnostic>& warnings);

/// One subcommand: add() declares it and its options on the tool, run() does it once parsed.
class Command {
 public:
  virtual ~Command() = default;
  virtual CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) = 0;
  virtual int run() = 0;
};

}  // namespace mvdc::cli
