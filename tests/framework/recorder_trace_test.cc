// The Recorder's CSV is byte for byte trace.csv's (runner/trace_writer.h) for the same columns
// and rows: both format through framework/csv_format.h.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/recorder.h"
#include "runner/trace_writer.h"

namespace mvdc {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RecorderTrace, TheRecordersCsvIsByteIdenticalToTraceWriters) {
  const std::vector<std::string> columns{"t", "ee.x", "ee.z", "f_sensed.z", "tau.1", "proximity.1", "faults"};
  const double inf = std::numeric_limits<double>::infinity();
  const fs::path trace = fs::temp_directory_path() / ("mvdc_recorder_trace_" + std::to_string(::getpid()) + ".csv");
  const fs::path log = fs::temp_directory_path() / ("mvdc_recorder_log_" + std::to_string(::getpid()) + ".csv");
  sim::TraceWriter writer(trace.string(), columns);
  Recorder recorder(columns, 64);
  std::FILE* file = std::fopen(log.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  std::size_t rows = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.001 * k;
    const std::vector<double> row{t,
                                  0.5 + 0.01 * std::sin(3 * t),
                                  -0.505 + 1e-9 * k,
                                  k % 500 == 7 ? std::numeric_limits<double>::quiet_NaN() : 10 * std::tanh(t),
                                  -1.0 / (k + 1),
                                  k % 3 == 0 ? inf : 1e-300 * k,
                                  static_cast<double>(k % 4 == 0 ? 0 : 1u << (k % 8))};
    writer.row(row);
    ASSERT_TRUE(recorder.record(row));
    if (k % 50 == 49) rows += recorder.drain(file);  // chunked drains: the same bytes as one pass
  }
  writer.finish();
  rows += recorder.drain(file);
  std::fclose(file);
  EXPECT_EQ(rows, 3000u);
  const std::string expected = read_text(trace), actual = read_text(log);
  EXPECT_GT(expected.size(), 3000u * 20);
  EXPECT_TRUE(expected == actual) << "the Recorder's CSV differs from trace.csv (" << actual.size() << " against "
                                  << expected.size() << " bytes)";
  fs::remove(trace);
  fs::remove(log);
}

}  // namespace
}  // namespace mvdc
