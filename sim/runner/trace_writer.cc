#include "sim/runner/trace_writer.h"

#include <fmt/format.h>

namespace mvdc::sim {

TraceWriter::TraceWriter(const std::string& path, std::vector<std::string> columns)
    : columns_(std::move(columns)), file_(std::make_unique<AtomicFile>(path)) {
  buffer_.reserve(1 << 20);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += columns_[i];
  }
  buffer_ += '\n';
}

void TraceWriter::row(const std::vector<double>& values) {
  auto out = std::back_inserter(buffer_);
  for (std::size_t i = 0; i < values.size(); ++i) {
    // shortest representation that reads back to the same double
    if (i) buffer_ += ',';
    fmt::format_to(out, "{}", values[i]);
  }
  buffer_ += '\n';
  if (buffer_.size() > (1u << 20)) {
    file_->write(buffer_);
    buffer_.clear();
  }
}

void TraceWriter::finish() {
  file_->write(buffer_);
  buffer_.clear();
  file_->commit();
}

}  // namespace mvdc::sim
