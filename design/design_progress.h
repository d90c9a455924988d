// `mvdc design`'s lines on the study engine's progress reporter (studies/progress.h): points done
// by stage, then the comparison's samples, and its notes.
#pragma once

#include <atomic>
#include <string>

#include "design/design_study.h"
#include "studies/progress.h"

namespace mvdc::design {

class DesignProgress {
 public:
  explicit DesignProgress(bool enabled) : progress_(enabled) {}
  /// A new phase of `total` items ("points", "comparison samples").
  void begin(const std::string& what, long total);
  /// A point finished (counted by its stage).
  void point(const Candidate& candidate);
  /// An item of a phase that is not points finished.
  void item();
  /// A Monte Carlo sample of the points phase finished (shown on a terminal).
  void sample();
  /// Ends the line.
  void end();
  /// A line of its own (e.g. why there is no plot).
  void note(const std::string& text);

 private:
  studies::Progress progress_;
  // read by the line while the reporter holds its lock
  std::atomic<long> samples_{0};
  std::atomic<long> stages_[5] = {0, 0, 0, 0, 0};
};

}  // namespace mvdc::design
