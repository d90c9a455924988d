// mvdc replay, mvdc identify-tool, mvdc check-signs: a graph driven from a recorded log
// (docs/replay.md, docs/hardware.md); and mvdc rt-check, a graph's controller in the real-time loop.
#pragma once

#include <memory>

#include "tools/cli/cli_common.h"

namespace mvdc::cli {

std::unique_ptr<Command> replay_command();
std::unique_ptr<Command> identify_tool_command();
std::unique_ptr<Command> check_signs_command();
std::unique_ptr<Command> rt_check_command();

}  // namespace mvdc::cli
