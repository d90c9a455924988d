#include "design/study_kinds.h"

#include "analysis/stability_map.h"
#include "design/design_command.h"
#include "studies/sweep.h"

namespace mvdc::design {

const sim::StudyKinds& study_kinds() {
  static const sim::StudyKinds kinds = {&sim::sweep_study_kind(), &analysis::stability_map_study_kind(),
                                        &design_study_kind()};
  return kinds;
}

}  // namespace mvdc::design
