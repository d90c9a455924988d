// mvdc run (simulate a scenario's cases: traces, summaries, plots) and mvdc view (the HTML page
// of a run, docs/viewer.md).
#pragma once

#include <memory>

#include "tools/cli/cli_common.h"

namespace mvdc::cli {

std::unique_ptr<Command> run_command();
std::unique_ptr<Command> view_command();

}  // namespace mvdc::cli
