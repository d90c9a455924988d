#include "sim/design/study_kinds.h"

#include "sim/analysis/stability_map.h"
#include "sim/design/design_command.h"
#include "sim/runner/sweep.h"

namespace mvdc::design {

const sim::StudyKinds& study_kinds() {
  static const sim::StudyKinds kinds = {&sim::sweep_study_kind(), &analysis::stability_map_study_kind(),
                                        &design_study_kind()};
  return kinds;
}

}  // namespace mvdc::design
