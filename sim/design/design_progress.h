// The one progress reporter of `mvdc design` on stderr: points done by stage, then the
// comparison's samples, redrawn in place on a terminal (every tenth otherwise), and its notes.
#pragma once

#include <mutex>
#include <string>

#include "sim/design/design_study.h"

namespace mvdc::design {

class DesignProgress {
 public:
  explicit DesignProgress(bool enabled) : enabled_(enabled) {}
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
  void draw(bool force);
  bool enabled_;
  std::mutex mutex_;
  std::string what_;
  long total_ = 0, done_ = 0, samples_ = 0;
  long stages_[5] = {0, 0, 0, 0, 0};
  bool points_ = false, open_ = false;
};

}  // namespace mvdc::design
