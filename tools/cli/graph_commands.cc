#include "tools/cli/graph_commands.h"

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "design/design_keys.h"
#include "framework/graph_printer.h"
#include "framework/reference_doc.h"
#include "layers/builtins.h"
#include "scenario/scenario_keys.h"

#if MVDC_WITH_SIMULATOR
#include "analysis/margin_warnings.h"
#include "design/design_spec.h"
#include "scenario/scenario.h"
#endif

namespace mvdc::cli {

std::string without_simulator(const std::string& what) {
  return fmt::format("a {}: this mvdc was built without the simulator (MVDC_SIMULATOR=OFF); it reads graph files only",
                     what);
}

namespace {

#if MVDC_WITH_SIMULATOR
void validate_design_spec(const std::string& file, bool werror) {
  std::vector<Diagnostic> warnings;
  const design::DesignSpec spec = design::load_design_spec(file, &warnings);
  report_warnings(warnings, werror);
  std::size_t points = 1;
  for (const auto& p : spec.parameters) points *= p.values().size();
  std::cout << file << ": ok (design spec, " << points << (points == 1 ? " point" : " points")
            << warning_count(warnings) << ")\n";
}

void validate_scenario(const std::string& file, const std::vector<std::string>& sets, bool werror) {
  std::vector<Diagnostic> warnings;
  sim::ScenarioOptions options;
  options.sets = parse_set_arguments(sets);
  options.warnings = &warnings;
  auto cases = sim::load_scenario(file, options);
  analysis::append_margin_warnings(cases, options.sets, warnings);
  report_warnings(warnings, werror);
  const auto unbuilt = std::count_if(cases.begin(), cases.end(), [](const auto& c) { return !c.graph; });
  if (unbuilt > 0) {
    std::cout << file << ": ok without its plugins (scenario, " << cases.size()
              << (cases.size() == 1 ? " case" : " cases") << "; the controller of " << unbuilt
              << " uses types of plugins not loaded, not checked)\n";
    return;
  }
  std::cout << file << ": ok (scenario, " << cases.size() << (cases.size() == 1 ? " case" : " cases")
            << warning_count(warnings) << ")\n";
}
#else
void validate_design_spec(const std::string& file, bool) { throw_file_error(file, without_simulator("design spec")); }
void validate_scenario(const std::string& file, const std::vector<std::string>&, bool) {
  throw_file_error(file, without_simulator("scenario"));
}
#endif

void validate_graph(const std::string& file, const std::vector<std::string>& sets, bool werror) {
  std::vector<Diagnostic> warnings;
  auto graph = load_graph_with_sets(file, sets, &warnings);
  report_warnings(warnings, werror);
  if (graph)
    std::cout << file << ": ok (graph, " << graph->nodes().size() << " nodes" << warning_count(warnings) << ")\n";
  else
    std::cout << file << ": ok without its plugins (graph; " << types_not_loaded(warnings.size())
              << " of plugins not loaded, not checked)\n";
}

class Validate : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
#if MVDC_WITH_SIMULATOR
    const char* help = "check graph and scenario files; every error as FILE:LINE:COL, exit status 2";
#else
    const char* help =
        "check graph files (this build has no simulator: it refuses scenarios); every error as "
        "FILE:LINE:COL, exit status 2";
#endif
    auto* cmd = app.add_subcommand("validate", help);
    cmd->add_option("files", files_, "YAML files")->required();
    cmd->add_flag("--werror", werror_, "treat warnings as errors (exit status 2)");
    cmd->add_option("--set", sets_, "override PATH=VALUE before validation, in every file (repeatable)");
    plugin_flags.add_to(cmd, true);
    return cmd;
  }
  int run() override {
    int status = 0;
    for (const auto& file : files_) {
      try {
        if (is_design_spec(file))  // its scenario is read with the spec's own set:, not --set
          validate_design_spec(file, werror_);
        else if (is_scenario(file)) validate_scenario(file, sets_, werror_);
        else validate_graph(file, sets_, werror_);
      } catch (const ConfigError& e) {
        std::cerr << e.what() << '\n';
        status = kExitBadInput;
      }
    }
    return status;
  }

 private:
  std::vector<std::string> files_, sets_;
  bool werror_ = false;
};

class PrintGraph : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand("graph", "print the resolved graph in evaluation order with every parameter");
    cmd->add_option("file", file_, "graph YAML file")->required();
    cmd->add_flag("--dot", dot_, "print Graphviz dot instead");
    cmd->add_option("--set", sets_, "override PATH=VALUE before building (repeatable)");
    plugin_flags.add_to(cmd, true);
    return cmd;
  }
  int run() override {
    std::vector<Diagnostic> warnings;
    auto graph = load_graph_with_sets(file_, sets_, &warnings);
    if (!graph) {
      report_warnings(warnings, false);
      std::cout << file_ << ": not built: " << types_not_loaded(warnings.size()) << " of plugins not loaded\n";
      return 0;
    }
    std::cout << (dot_ ? graph_to_dot(*graph) : graph_to_text(*graph));
    return 0;
  }

 private:
  std::string file_;
  std::vector<std::string> sets_;
  bool dot_ = false;
};

class Reference : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand("reference",
                                   "print the YAML reference (Markdown): graph and scenario keys, every built-in type");
    cmd->add_flag("--no-plugins", plugin_flags.no_plugins, "load no plugin library (it never loads one)");
    return cmd;
  }
  int run() override {
    std::cout << yaml_reference_markdown(builtin_registry(),
                                         {sim::scenario_keys::reference_part(), design::design_keys::reference_part()});
    return 0;
  }
};

}  // namespace

std::unique_ptr<Command> validate_command() { return std::make_unique<Validate>(); }
std::unique_ptr<Command> graph_command() { return std::make_unique<PrintGraph>(); }
std::unique_ptr<Command> reference_command() { return std::make_unique<Reference>(); }

}  // namespace mvdc::cli
