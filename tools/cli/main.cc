// mvdc's commands: validate, list, run, sweep, analyze and test controller graphs and scenarios.
// Exit status: 0 success, 2 bad input (every error as FILE:LINE:COL: error: KEY.PATH: message),
// 1 any other failure (for `mvdc test`: an unmet expectation), 130 interrupted (SIGINT; finished
// cases are kept whole). Built with MVDC_SIMULATOR=OFF, it has the commands that need no
// simulator only (validate, graph, reference, replay, identify-tool, check-signs, rt-check).
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>

#include "framework/tool_identification.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/graph_commands.h"
#include "tools/cli/log_commands.h"
#include "tools/cli/version_line.h"
#include "tools/replay_log.h"
#include "tools/rt_check.h"

#if MVDC_WITH_SIMULATOR
#include "runner/view_page.h"
#include "tools/cli/run_command.h"
#include "tools/cli/study_commands.h"
#endif

namespace {

extern "C" void on_sigint(int) { mvdc::cli::g_cancel.store(true); }

// The subcommands, in the order of `mvdc --help`.
std::vector<std::unique_ptr<mvdc::cli::Command>> all_commands() {
  namespace cli = mvdc::cli;
  std::vector<std::unique_ptr<cli::Command>> c;
  c.push_back(cli::validate_command());
  c.push_back(cli::graph_command());
  c.push_back(cli::reference_command());
#if MVDC_WITH_SIMULATOR
  c.push_back(cli::run_command());
  c.push_back(cli::view_command());
  c.push_back(cli::sweep_command());
  c.push_back(cli::merge_command());
  c.push_back(cli::design_command());
  c.push_back(cli::analyze_command());
  c.push_back(cli::stability_map_command());
  c.push_back(cli::test_command());
#endif
  c.push_back(cli::replay_command());
  c.push_back(cli::identify_tool_command());
  c.push_back(cli::check_signs_command());
  c.push_back(cli::rt_check_command());
  return c;
}

// The parsed subcommand, run; its errors as exit statuses (2: bad input).
int run_parsed(const std::vector<std::pair<CLI::App*, mvdc::cli::Command*>>& commands) {
  try {
    for (const auto& [app, command] : commands)
      if (*app) return command->run();
  } catch (const mvdc::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return mvdc::cli::kExitBadInput;
  } catch (const mvdc::sim::RtCheckError& e) {
    std::cerr << e.what() << '\n';
    return mvdc::cli::kExitBadInput;
  } catch (const mvdc::sim::LogError& e) {
    std::cerr << e.what() << '\n';
    return mvdc::cli::kExitBadInput;
#if MVDC_WITH_SIMULATOR
  } catch (const mvdc::sim::ViewError& e) {
    std::cerr << e.what() << '\n';
    return mvdc::cli::kExitBadInput;
#endif
  } catch (const mvdc::IllPosedPoses& e) {
    std::cerr << e.what() << '\n';
    return mvdc::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mvdc: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

#if !MVDC_WITH_SIMULATOR
// `mvdc run ...` of a tool built without the simulator: absent from --help, and refused in one line.
bool refuse_simulator_command(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view name = argv[1];
  for (const char* c : {"run", "view", "sweep", "merge", "design", "analyze", "stability-map", "test"}) {
    if (name != c) continue;
    std::cerr << "mvdc: error: " << name
              << " needs the simulator: this mvdc was built without it (MVDC_SIMULATOR=OFF); mvdc --help lists what "
                 "it has\n";
    return true;
  }
  return false;
}
#endif

}  // namespace

// The commands' main, called by the `mvdc` program (launcher.cc, which answers `mvdc --version` alone).
extern "C" __attribute__((visibility("default"))) int mvdc_cli_main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Every case builds and frees a Bullet world and a few MB of buffers: keep freed memory in the
  // process for the next case (and the other worker threads) rather than unmapping it and faulting
  // it in again (about 10 % of a short `mvdc run`, docs/performance.md).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
#if !MVDC_WITH_SIMULATOR
  if (refuse_simulator_command(argc, argv)) return mvdc::cli::kExitBadInput;
#endif
  CLI::App app{"mvdc: force control with multiple virtual dynamics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(mvdc::cli::version_line().text),
                       "print the version and the plugin ABI version, and exit");
  mvdc::cli::PluginFlags plugin_flags;
  const auto commands = all_commands();
  std::vector<std::pair<CLI::App*, mvdc::cli::Command*>> added;
  for (const auto& command : commands) added.emplace_back(command->add(app, plugin_flags), command.get());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : mvdc::cli::kExitBadInput;
  }
  // before any file is read: every graph of this process is built with it
  mvdc::set_default_plugin_policy(plugin_flags.policy());
  std::signal(SIGINT, on_sigint);
  return run_parsed(added);
}
