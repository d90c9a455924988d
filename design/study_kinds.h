// The one table of study kinds `mvdc merge` joins: the sweep, the stability map and the design,
// each declared next to its own code (sweep_study_kind, stability_map_study_kind,
// design_study_kind). Here because this library is the one that sees all three.
#pragma once

#include "studies/study_kind.h"

namespace mvdc::design {

/// sweep, stability-map, design: the order the messages name them in.
const sim::StudyKinds& study_kinds();

}  // namespace mvdc::design
