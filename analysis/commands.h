// The `mvdc analyze` and `mvdc stability-map` subcommands (called from tools/cli/main.cc).
// Bad input throws mvdc::ConfigError (exit status 2); other failures std::exception (1).
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace mvdc::analysis {

struct AnalyzeCommand {
  std::string format = "text";  ///< text | json
  std::string at = "last";      ///< --at: last | waypoint:K | time:S (analysis/analysis_point.h)
  bool werror = false;          ///< the load's and the margin warnings as errors
};

/// The help text of --at (analyze and stability-map).
inline constexpr const char* kAtHelp =
    "where a moving source is held for the analysis: last (its last waypoint, the default), waypoint:K "
    "(waypoints[K], from 0) or time:S (where it is S s after the reset); the fixed point, velocity zero";

struct StabilityMapCommand {
  std::string param;  ///< PATH=v1,v2,...
  std::string delay;  ///< FROM:TO:STEP
  bool simulate = false;
  int jobs = 2;
  std::string shard;        ///< K/N: only the K-th of N slices of the cells (job arrays)
  std::string out_dir;      ///< default out/<scenario>_stability_map
  std::string at = "last";  ///< --at, as for analyze
  bool werror = false;      ///< as for analyze
};

int analyze_command(const std::string& scenario, const std::vector<std::string>& sets,
                    const std::vector<std::string>& cases, const AnalyzeCommand& command);
int stability_map_command(const std::string& scenario, const std::vector<std::string>& sets,
                          const std::vector<std::string>& cases, const StabilityMapCommand& command,
                          const std::atomic<bool>* cancel);

}  // namespace mvdc::analysis
