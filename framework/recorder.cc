#include "framework/recorder.h"

#include <algorithm>
#include <stdexcept>
#include <string_view>

#include "framework/csv_format.h"

namespace mvdc {

namespace {

// The drain formats this many rows at a time, then frees their slots (the producer gets room back
// while the rest is formatted).
constexpr std::size_t kChunkRows = 64;

std::vector<std::string> checked_columns(std::vector<std::string> columns) {
  if (columns.empty()) throw std::invalid_argument("a Recorder needs at least one column");
  for (const auto& c : columns) {
    if (c.empty() || c.find_first_of(",\r\n") != std::string::npos)
      throw std::invalid_argument("Recorder column '" + c +
                                  "': a column name must be non-empty, without ',' or a line break");
  }
  return columns;
}

}  // namespace

Recorder::Recorder(std::vector<std::string> columns, std::size_t capacity_rows)
    : columns_(checked_columns(std::move(columns))),
      capacity_(capacity_rows > 0 ? capacity_rows
                                  : throw std::invalid_argument("a Recorder needs a capacity of at least 1 row")),
      values_(new double[capacity_ * columns_.size()]()),
      text_(new char[std::min(kChunkRows, capacity_) * columns_.size() * (kMaxCsvNumberChars + 1)]) {}

template <class Write>
std::size_t Recorder::drain_into(Write&& write) {
  if (!header_written_) {
    write(std::string_view(csv_header(columns_)));
    header_written_ = true;
  }
  const std::size_t width = columns_.size();
  const std::uint64_t head = head_.load(std::memory_order_acquire);  // sees the rows before it
  std::uint64_t tail = tail_.load(std::memory_order_relaxed);        // only this thread writes it
  const std::uint64_t first = tail;
  while (tail != head) {
    const std::uint64_t end = std::min<std::uint64_t>(head, tail + kChunkRows);
    char* out = text_.get();
    for (std::uint64_t k = tail; k != end; ++k) {
      const double* row = values_.get() + static_cast<std::size_t>(k % capacity_) * width;
      for (std::size_t i = 0; i < width; ++i) {
        out = write_csv_number(out, row[i]);
        *out++ = i + 1 == width ? '\n' : ',';
      }
    }
    tail = end;
    tail_.store(tail, std::memory_order_release);  // the rows are copied out: free their slots
    write(std::string_view(text_.get(), static_cast<std::size_t>(out - text_.get())));
  }
  return static_cast<std::size_t>(tail - first);
}

std::size_t Recorder::drain(std::FILE* file) {
  return drain_into([&](std::string_view text) {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
      write_errors_.fetch_add(1, std::memory_order_relaxed);
  });
}

std::size_t Recorder::drain(std::string& out) {
  return drain_into([&](std::string_view text) { out.append(text); });
}

}  // namespace mvdc
