#include "design/design_progress.h"

#include <fmt/format.h>

namespace mvdc::design {

void DesignProgress::begin(const std::string& what, long total) {
  samples_ = 0;
  for (auto& s : stages_) s = 0;
  const bool points = what == "points";
  progress_.begin(total, [this, what, points](long done, long all) {
    std::string line = studies::progress_bar(done, all) + " " + what;
    if (points) {
      line += fmt::format(": {} screened out, {} nominal failed, {} rejected, {} undecided, {} certified; {} samples",
                          stages_[0].load(), stages_[1].load(), stages_[2].load(), stages_[3].load(), stages_[4].load(),
                          samples_.load());
    }
    return line;
  });
}

void DesignProgress::point(const Candidate& candidate) {
  ++stages_[static_cast<int>(candidate.stage)];
  progress_.step();
}

void DesignProgress::item() { progress_.step(); }

void DesignProgress::sample() {
  ++samples_;
  progress_.redraw();
}

void DesignProgress::end() { progress_.end(); }

void DesignProgress::note(const std::string& text) { progress_.note(text); }

}  // namespace mvdc::design
