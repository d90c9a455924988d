#include "runner/trace_writer.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "framework/csv_format.h"

namespace mvdc::sim {

namespace {

// Rows buffered as numbers before they are formatted: 8 MB of doubles. A run longer than that
// (e.g. 36 000 rows of 29 columns) formats a block in the loop once every so many steps.
constexpr std::size_t kMaxBufferedValues = std::size_t{1} << 20;

}  // namespace

TraceWriter::TraceWriter(const std::string& path, std::vector<std::string> columns, std::size_t expected_rows)
    : columns_(std::move(columns)), file_(std::make_unique<AtomicFile>(path)) {
  values_.reserve(std::min(kMaxBufferedValues, expected_rows * columns_.size()));
  file_->write(csv_header(columns_));
}

void TraceWriter::row(const std::vector<double>& values) {
  if (values_.size() + values.size() > kMaxBufferedValues && !values_.empty()) flush_rows();
  values_.insert(values_.end(), values.begin(), values.end());
}

void TraceWriter::keep_columns(const std::vector<std::string>& names) {
  kept_columns_.clear();
  for (const auto& name : names) {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end()) throw std::invalid_argument("TraceWriter: no trace column '" + name + "'");
    kept_columns_.push_back(static_cast<std::size_t>(it - columns_.begin()));
  }
}

void TraceWriter::flush_rows() {
  const std::size_t width = columns_.size();
  if (!kept_columns_.empty()) {
    for (std::size_t start = 0; start < values_.size(); start += width) {
      for (std::size_t c : kept_columns_) kept_.push_back(values_[start + c]);
    }
  }
  // one pass into a buffer of the largest possible size (no growth, no per-value append)
  const std::unique_ptr<char[]> text(new char[values_.size() * (kMaxCsvNumberChars + 1)]);
  char* out = text.get();
  for (std::size_t i = 0; i < values_.size(); ++i) {
    out = write_csv_number(out, values_[i]);
    *out++ = (i + 1) % width == 0 ? '\n' : ',';
  }
  file_->write(std::string_view(text.get(), static_cast<std::size_t>(out - text.get())));
  values_.clear();
}

void TraceWriter::finish() {
  flush_rows();
  file_->commit();
}

}  // namespace mvdc::sim
