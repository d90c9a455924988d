// mvdc sweep, merge, design, analyze, stability-map and test: the commands that study a scenario
// over many runs, or check it (docs/cluster.md, docs/design.md, docs/analysis.md, docs/testing.md).
#pragma once

#include <memory>

#include "tools/cli/cli_common.h"

namespace mvdc::cli {

std::unique_ptr<Command> sweep_command();
std::unique_ptr<Command> merge_command();
std::unique_ptr<Command> design_command();
std::unique_ptr<Command> analyze_command();
std::unique_ptr<Command> stability_map_command();
std::unique_ptr<Command> test_command();

}  // namespace mvdc::cli
