#include "sim/design/design_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace mvdc::design {

void DesignProgress::begin(const std::string& what, long total) {
  std::lock_guard<std::mutex> lock(mutex_);
  what_ = what;
  total_ = total;
  done_ = 0;
  samples_ = 0;
  points_ = what == "points";
  for (long& s : stages_) s = 0;
}

void DesignProgress::point(const Candidate& candidate) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stages_[static_cast<int>(candidate.stage)];
  ++done_;
  draw(false);
}

void DesignProgress::item() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  draw(false);
}

void DesignProgress::sample() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++samples_;
  if (enabled_ && ::isatty(STDERR_FILENO)) draw(false);
}

void DesignProgress::end() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_ && open_) std::fputc('\n', stderr);
  open_ = false;
}

void DesignProgress::note(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_) return;
  if (open_) std::fputc('\n', stderr);
  open_ = false;
  std::fprintf(stderr, "  %s\n", text.c_str());
}

void DesignProgress::draw(bool force) {
  if (!enabled_ || total_ <= 0) return;
  const bool tty = ::isatty(STDERR_FILENO);
  const long tenth = std::max(1L, total_ / 10);
  if (!tty && !force && done_ != total_ && done_ % tenth != 0) return;
  const int width = 30;
  const int filled = static_cast<int>(static_cast<double>(done_) / static_cast<double>(total_) * width);
  std::string line = fmt::format("[{}{}] {}/{} {}", std::string(static_cast<std::size_t>(filled), '#'),
                                 std::string(static_cast<std::size_t>(width - filled), ' '), done_, total_, what_);
  if (points_) {
    line += fmt::format(": {} screened out, {} nominal failed, {} rejected, {} undecided, {} certified; {} samples",
                        stages_[0], stages_[1], stages_[2], stages_[3], stages_[4], samples_);
  }
  if (tty) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    open_ = done_ != total_;
    if (!open_) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace mvdc::design
