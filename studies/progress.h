// The study engine's one progress reporter, on stderr: a phase counts `total` items; its line is
// redrawn in place on a terminal (`\r`, the rest of the line cleared) and ended when the phase is
// whole; otherwise a line every tenth of the items and at the end. Notes are lines of their own.
// Thread-safe: the executor's finish calls it one at a time, Python's callers from any thread.
#pragma once

#include <functional>
#include <mutex>
#include <string>

namespace mvdc::studies {

/// "[#########                     ] done/total": the bar of 30 characters most phases print.
std::string progress_bar(long done, long total);

class Progress {
 public:
  /// The line of a phase after `done` of `total` items (without `\r` or newline).
  using Line = std::function<std::string(long done, long total)>;

  /// `enabled` false: prints nothing. `tty`: stderr is a terminal (isatty by default).
  explicit Progress(bool enabled);
  Progress(bool enabled, bool tty);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// A new phase of `total` items (the line drawn by `line`); `terminal_only`: drawn on a terminal
  /// only (a single run's percentage).
  void begin(long total, Line line, bool terminal_only = false);
  /// One more item finished: drawn on a terminal, otherwise every tenth and the last.
  void step();
  /// `done` items finished (drawn as by step when it changed).
  void set(long done);
  /// The line drawn again on a terminal (its text changed without an item finishing).
  void redraw();
  /// Ends an open line (an unfinished phase on a terminal).
  void end();
  /// "  text" on a line of its own.
  void note(const std::string& text);

  bool tty() const { return tty_; }

 private:
  void draw(bool counted);
  bool enabled_, tty_;
  std::mutex mutex_;
  Line line_;
  long total_ = 0, done_ = 0;
  bool terminal_only_ = false, open_ = false;
};

}  // namespace mvdc::studies
