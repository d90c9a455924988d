// Recorder: the log of a real-time control loop (docs/realtime-api.md, "Recording in the loop").
//
// A single-producer single-consumer ring of rows of doubles, allocated at construction. The control
// thread copies one row in per step with record(): no allocation, no lock, no I/O, never blocks;
// when the ring is full the row is dropped and counted. Another thread (the drain thread,
// RecorderDrain in framework/recorder_drain.h, or a loop of your own) formats what it finds with
// drain() into CSV in the trace format (framework/csv_format.h: the same bytes as trace.csv for the
// same columns and rows). Exactly one thread may record and exactly one may drain.
//
//   Recorder recorder({"seq", "t", "tau.1"}, 4096);   // before the loop: 4096 rows of room
//   // control thread, every step:  recorder.record(row);   // false: dropped (counted)
//   // drain thread, every 10 ms:   recorder.drain(file);
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mvdc {

class Recorder {
 public:
  /// Room for `capacity_rows` rows not yet drained, of one value per column. Throws
  /// std::invalid_argument for no column, a column name that is empty or holds ',' or a line break,
  /// or a capacity of 0.
  Recorder(std::vector<std::string> columns, std::size_t capacity_rows);
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t width() const { return columns_.size(); }
  std::size_t capacity() const { return capacity_; }

  /// Control thread: copies `row` (one value per column) into the ring. Returns false and keeps
  /// nothing when the ring is full (counted in dropped()) or `row` has the wrong size (counted in
  /// wrong_size()). Never blocks, allocates, locks or does I/O.
  bool record(std::span<const double> row) {
    if (row.size() != columns_.size()) {
      wrong_size_.store(wrong_size_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    const std::uint64_t head = head_.load(std::memory_order_relaxed);  // only this thread writes it
    if (head - tail_.load(std::memory_order_acquire) >= capacity_) {   // full: the drain is behind
      dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    double* slot = values_.get() + static_cast<std::size_t>(head % capacity_) * columns_.size();
    for (std::size_t i = 0; i < row.size(); ++i) slot[i] = row[i];
    head_.store(head + 1, std::memory_order_release);  // publishes the row
    return true;
  }

  /// Drain thread: writes the header line on its first call, then every row recorded so far, in
  /// the order recorded, as CSV lines, and frees their slots. Returns the rows written. Does not
  /// flush `file`. A write error is counted in write_errors() (the rows are freed all the same).
  std::size_t drain(std::FILE* file);
  /// The same into a string (appended): for a writer that is not a FILE.
  std::size_t drain(std::string& out);

  /// Rows kept by record() since construction (the drained ones included).
  std::uint64_t recorded() const { return head_.load(std::memory_order_acquire); }
  /// Rows written by drain() since construction.
  std::uint64_t drained() const { return tail_.load(std::memory_order_acquire); }
  /// Rows record() refused because the ring was full.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  /// Rows record() refused because they had the wrong number of values.
  std::uint64_t wrong_size() const { return wrong_size_.load(std::memory_order_relaxed); }
  /// Writes by drain(FILE*) that failed (an fwrite that wrote less than asked).
  std::uint64_t write_errors() const { return write_errors_.load(std::memory_order_relaxed); }

 private:
  template <class Write>
  std::size_t drain_into(Write&& write);

  std::vector<std::string> columns_;
  std::size_t capacity_;
  std::unique_ptr<double[]> values_;                // capacity_ rows, row-major
  std::unique_ptr<char[]> text_;                    // the drain's formatting buffer: kChunkRows rows
  bool header_written_ = false;                     // drain thread only
  alignas(64) std::atomic<std::uint64_t> head_{0};  ///< rows recorded (written by the producer)
  alignas(64) std::atomic<std::uint64_t> tail_{0};  ///< rows drained (written by the consumer)
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> wrong_size_{0};
  std::atomic<std::uint64_t> write_errors_{0};
};

}  // namespace mvdc
