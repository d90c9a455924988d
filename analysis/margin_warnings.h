// Margins where they matter (docs/analysis.md, "Margin warnings"): located warnings when a
// case's loop dead time is beyond, or within kMarginHeadroom of, its predicted delay margin, and
// when a scheduled `set:` event would bring the margin there. `validate`, `run`, `analyze` and
// `stability-map` print them (--werror makes them errors).
#pragma once

#include <string>
#include <vector>

#include "framework/diagnostics.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

/// A dead time above this fraction of the predicted margin warns: the model's own error on the
/// shipped arms reaches +25 % (the Panda at zeta = 2, docs/analysis.md).
inline constexpr double kMarginHeadroom = 0.8;

/// The warnings of one loaded case; `sets` are the --set overrides it was loaded with (a `set:`
/// event is analysed by loading the case again with its values on top). A case the analysis
/// refuses, or one whose controller was not built, has none.
std::vector<Diagnostic> margin_warnings(const sim::ScenarioCase& c, const std::vector<Override>& sets);

/// margin_warnings of every case, appended to `warnings` (each once).
void append_margin_warnings(const std::vector<sim::ScenarioCase>& cases, const std::vector<Override>& sets,
                            std::vector<Diagnostic>& warnings);

}  // namespace mvdc::analysis
