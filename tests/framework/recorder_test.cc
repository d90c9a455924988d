// Recorder (framework/recorder.h) and RecorderDrain (framework/recorder_drain.h): the rows come out
// whole and in order in the trace format, a full ring drops and counts exactly, a row of the wrong
// size is refused apart, no row is lost at ten times a 1 kHz loop's rate, and a drain slowed on
// purpose loses exactly the rows it could not hold, each one accounted for by its sequence number.
#include "framework/recorder.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "framework/recorder_drain.h"

namespace mvdc {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) v.push_back(std::strtod(field.c_str(), nullptr));
  return v;
}

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("mvdc_recorder_test_" + std::to_string(::getpid()) + "_" + name);
}

// A row of `width` values identified by its sequence number k (column 0) and its time (column 1).
void make_row(std::vector<double>& row, std::uint64_t k) {
  row[0] = static_cast<double>(k);
  row[1] = 0.001 * static_cast<double>(k);
  for (std::size_t i = 2; i < row.size(); ++i)
    row[i] = std::sin(0.001 * static_cast<double>(k) * static_cast<double>(i));
}

std::vector<std::string> columns_of_width(std::size_t width) {
  std::vector<std::string> c{"seq", "t"};
  for (std::size_t i = 2; i < width; ++i) c.push_back("v." + std::to_string(i));
  return c;
}

TEST(Recorder, WritesTheHeaderOnceThenTheRowsInOrder) {
  Recorder recorder({"seq", "x"}, 4);
  EXPECT_EQ(recorder.width(), 2u);
  EXPECT_EQ(recorder.capacity(), 4u);
  std::string out;
  EXPECT_EQ(recorder.drain(out), 0u);
  EXPECT_EQ(out, "seq,x\n");
  const double a[] = {0, 0.1}, b[] = {1, -2.5};
  EXPECT_TRUE(recorder.record(a));
  EXPECT_TRUE(recorder.record(b));
  EXPECT_EQ(recorder.drain(out), 2u);
  EXPECT_EQ(out, "seq,x\n0,0.1\n1,-2.5\n");
  EXPECT_EQ(recorder.drain(out), 0u);  // nothing new, no second header
  EXPECT_EQ(out, "seq,x\n0,0.1\n1,-2.5\n");
  EXPECT_EQ(recorder.recorded(), 2u);
  EXPECT_EQ(recorder.drained(), 2u);
}

TEST(Recorder, AFullRingDropsAndCountsExactly) {
  Recorder recorder({"seq"}, 4);
  std::string out;
  for (int k = 0; k < 10; ++k) {
    const double row[] = {static_cast<double>(k)};
    EXPECT_EQ(recorder.record(row), k < 4) << k;
  }
  EXPECT_EQ(recorder.recorded(), 4u);
  EXPECT_EQ(recorder.dropped(), 6u);
  EXPECT_EQ(recorder.drain(out), 4u);
  for (int k = 10; k < 17; ++k) {  // the ring wraps: slots 0..3 again
    const double row[] = {static_cast<double>(k)};
    EXPECT_EQ(recorder.record(row), k < 14) << k;
  }
  EXPECT_EQ(recorder.drain(out), 4u);
  EXPECT_EQ(out, "seq\n0\n1\n2\n3\n10\n11\n12\n13\n");
  EXPECT_EQ(recorder.recorded(), 8u);
  EXPECT_EQ(recorder.dropped(), 9u);
  EXPECT_EQ(recorder.wrong_size(), 0u);
}

TEST(Recorder, ARowOfTheWrongSizeIsRefusedAndCountedApart) {
  Recorder recorder({"a", "b"}, 2);
  const double one[] = {1}, three[] = {1, 2, 3}, two[] = {1, 2};
  EXPECT_FALSE(recorder.record(one));
  EXPECT_FALSE(recorder.record(three));
  EXPECT_TRUE(recorder.record(two));
  EXPECT_TRUE(recorder.record(two));
  EXPECT_FALSE(recorder.record(one));  // wrong size wins over full: counted as wrong size
  EXPECT_FALSE(recorder.record(two));  // full
  EXPECT_EQ(recorder.wrong_size(), 3u);
  EXPECT_EQ(recorder.dropped(), 1u);
  EXPECT_EQ(recorder.recorded(), 2u);
}

TEST(Recorder, RefusesNoColumnABadNameAndNoCapacity) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([] { Recorder r({}, 4); }), "a Recorder needs at least one column");
  EXPECT_EQ(message([] { Recorder r({"a"}, 0); }), "a Recorder needs a capacity of at least 1 row");
  EXPECT_EQ(message([] {
              Recorder r({"a", "b,c"}, 4);
            }),
            "Recorder column 'b,c': a column name must be non-empty, without ',' or a line break");
  EXPECT_EQ(message([] { Recorder r({""}, 4); }),
            "Recorder column '': a column name must be non-empty, without ',' or a line break");
}

TEST(Recorder, NumbersAreTheShortestTextThatReadsBackExactly) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values{0.1,   1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308, inf, -inf,
                                   60000, 1e21,      1e-7, -12.5};
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < values.size() + 1; ++i) columns.push_back("c" + std::to_string(i));
  Recorder recorder(columns, 1);
  std::vector<double> row = values;
  row.push_back(std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(recorder.record(row));
  std::string out;
  recorder.drain(out);
  const auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "0.1,0.3333333333333333,-0,5e-324,1.7976931348623157e+308,inf,-inf,60000,1e+21,1e-07,-12.5,nan");
  const auto back = numbers_of(lines[1]);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(back[i], values[i]) << i;
  EXPECT_TRUE(std::isnan(back.back()));
}

// The issue asks for no loss at 1 kHz over 60 s of steps (60 000 rows) with a normal drain. What
// can lose a row is the ring filling between two drains: rows arriving per drain period against
// the capacity. Here the producer runs at 10 kHz for 6 s: the same 60 000 rows (the same index
// arithmetic, the same wrap-arounds of the ring), but ten times as many rows per drain period as
// a 1 kHz loop, so a pass here is a pass at 1 kHz with a margin of ten, in 6 s of test time
// instead of 60. The ring: 4096 rows (4 s of a 1 kHz loop, rows = rate x the longest stall).
TEST(Recorder, NoRowIsLostAtTenTimesTheRateOfAOneKilohertzLoop) {
  constexpr std::uint64_t kRows = 60000;
  constexpr std::size_t kWidth = 30;
  const fs::path path = temp_path("no_loss.csv");
  Recorder recorder(columns_of_width(kWidth), 4096);
  std::vector<double> row(kWidth);
  std::uint64_t refused = 0, largest_backlog = 0;
  {
    RecorderDrain drain(recorder, path.string(), std::chrono::milliseconds(10));
    const auto start = Clock::now();
    for (std::uint64_t k = 0; k < kRows; ++k) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(100 * k));  // 10 kHz, no drift
      make_row(row, k);
      if (!recorder.record(row)) ++refused;
      largest_backlog = std::max(largest_backlog, recorder.recorded() - recorder.drained());
    }
    drain.stop();
    EXPECT_GE(drain.drains(), 100u);  // it drained along the way (6 s / 10 ms = 600), not once at the end
  }
  RecordProperty("largest_backlog_rows", static_cast<int>(largest_backlog));
  EXPECT_EQ(refused, 0u);
  EXPECT_EQ(recorder.dropped(), 0u);
  EXPECT_EQ(recorder.recorded(), kRows);
  EXPECT_EQ(recorder.drained(), kRows);
  const auto lines = lines_of(read_text(path));
  ASSERT_EQ(lines.size(), kRows + 1);
  EXPECT_EQ(lines[0].substr(0, 13), "seq,t,v.2,v.3");
  std::uint64_t wrong = 0;
  for (std::uint64_t k = 0; k < kRows; ++k) {
    make_row(row, k);
    if (numbers_of(lines[k + 1]) != row) ++wrong;  // every value reads back bit for bit, in order
  }
  EXPECT_EQ(wrong, 0u);
  fs::remove(path);
}

// A drain that sleeps 200 ms between drains behind a ring of 256 rows, against a 10 kHz producer:
// 2000 rows arrive per drain, most are dropped. The accounting is exact: record() said true for
// exactly the rows in the file, in order, and recorded + dropped = offered.
TEST(Recorder, ASlowDrainLosesExactlyTheRowsItCouldNotHold) {
  constexpr std::uint64_t kRows = 10000;
  constexpr std::size_t kWidth = 8;
  const fs::path path = temp_path("slow.csv");
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  Recorder recorder(columns_of_width(kWidth), 256);
  std::atomic<bool> producing{true};
  std::thread drain([&] {
    while (producing.load()) {
      recorder.drain(file);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // slowed on purpose
    }
    recorder.drain(file);  // the final drain
  });
  std::vector<double> row(kWidth);
  std::vector<std::uint64_t> accepted;
  accepted.reserve(kRows);
  const auto start = Clock::now();
  for (std::uint64_t k = 0; k < kRows; ++k) {
    std::this_thread::sleep_until(start + std::chrono::microseconds(100 * k));
    make_row(row, k);
    if (recorder.record(row)) accepted.push_back(k);
  }
  producing = false;
  drain.join();
  std::fclose(file);
  RecordProperty("recorded_rows", static_cast<int>(recorder.recorded()));
  RecordProperty("dropped_rows", static_cast<int>(recorder.dropped()));
  EXPECT_EQ(recorder.recorded() + recorder.dropped(), kRows);
  EXPECT_EQ(recorder.recorded(), accepted.size());
  EXPECT_GT(recorder.dropped(), kRows / 2);  // the slow drain did make it drop (about 4 in 5)
  EXPECT_EQ(recorder.wrong_size(), 0u);
  const auto lines = lines_of(read_text(path));
  ASSERT_EQ(lines.size(), accepted.size() + 1);
  std::uint64_t wrong = 0;
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    make_row(row, accepted[i]);
    if (numbers_of(lines[i + 1]) != row) ++wrong;  // exactly the accepted rows, in order, whole
  }
  EXPECT_EQ(wrong, 0u);
  fs::remove(path);
}

TEST(RecorderDrain, StopDrainsWhatIsLeftAndTheFileHasAHeaderWithoutRows) {
  const fs::path path = temp_path("stop.csv");
  Recorder recorder({"seq", "x"}, 16);
  RecorderDrain drain(recorder, path.string(), std::chrono::milliseconds(1000));  // never wakes before stop
  for (int k = 0; k < 3; ++k) {
    const double row[] = {static_cast<double>(k), 0.5 * k};
    ASSERT_TRUE(recorder.record(row));
  }
  drain.stop();
  drain.stop();  // idempotent
  EXPECT_EQ(read_text(path), "seq,x\n0,0\n1,0.5\n2,1\n");
  EXPECT_EQ(drain.drains(), 1u);  // the final drain only
  const fs::path empty = temp_path("empty.csv");
  Recorder idle({"seq", "x"}, 16);
  { RecorderDrain nothing(idle, empty.string(), std::chrono::milliseconds(5)); }  // the destructor stops it
  EXPECT_EQ(read_text(empty), "seq,x\n");                                         // no row: the header all the same
  fs::remove(path);
  fs::remove(empty);
}

TEST(RecorderDrain, AFileThatCannotBeWrittenIsAClearError) {
  Recorder recorder({"a"}, 1);
  try {
    RecorderDrain drain(recorder, "/nonexistent-dir/log.csv", std::chrono::milliseconds(10));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write '/nonexistent-dir/log.csv': No such file or directory");
  }
  try {
    RecorderDrain drain(recorder, temp_path("never.csv").string(), std::chrono::milliseconds(0));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a RecorderDrain needs a period of at least 1 ms");
  }
}

}  // namespace
}  // namespace mvdc
