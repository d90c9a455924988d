#include "studies/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace mvdc::studies {

std::string progress_bar(long done, long total) {
  const int width = 30;
  const int filled = static_cast<int>(static_cast<double>(done) / static_cast<double>(total) * width);
  return fmt::format("[{}{}] {}/{}", std::string(static_cast<std::size_t>(filled), '#'),
                     std::string(static_cast<std::size_t>(width - filled), ' '), done, total);
}

Progress::Progress(bool enabled) : Progress(enabled, ::isatty(STDERR_FILENO) != 0) {}

Progress::Progress(bool enabled, bool tty) : enabled_(enabled), tty_(tty) {}

Progress::~Progress() = default;

void Progress::begin(long total, Line line, bool terminal_only) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
  done_ = 0;
  line_ = std::move(line);
  terminal_only_ = terminal_only;
}

void Progress::step() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  draw(true);
}

void Progress::set(long done) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done == done_) return;
  done_ = done;
  draw(true);
}

void Progress::redraw() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_) draw(false);
}

void Progress::end() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_ && open_) std::fputc('\n', stderr);
  open_ = false;
}

void Progress::note(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_) return;
  if (open_) std::fputc('\n', stderr);
  open_ = false;
  std::fprintf(stderr, "  %s\n", text.c_str());
}

void Progress::draw(bool counted) {
  if (!enabled_ || total_ <= 0 || !line_ || (terminal_only_ && !tty_)) return;
  if (!tty_ && counted && done_ != total_ && done_ % std::max(1L, total_ / 10) != 0) return;
  const std::string line = line_(done_, total_);
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    open_ = done_ != total_;
    if (!open_) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace mvdc::studies
