// mvdc validate, mvdc graph, mvdc reference: the commands that read graph (and scenario) files
// without running them.
#pragma once

#include <memory>

#include "tools/cli/cli_common.h"

namespace mvdc::cli {

std::unique_ptr<Command> validate_command();
std::unique_ptr<Command> graph_command();
std::unique_ptr<Command> reference_command();

/// The one-line refusal of a scenario (or design spec) by a tool built without the simulator.
std::string without_simulator(const std::string& what);

}  // namespace mvdc::cli
