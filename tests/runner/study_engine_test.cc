// The study engine (studies/): the executor's worker hooks and thread count, and the progress
// reporter's lines, as every study front end (run, sweep, stability-map, test, design) prints them.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "studies/executor.h"
#include "studies/progress.h"

namespace {

using mvdc::studies::execute;
using mvdc::studies::Progress;
using mvdc::studies::WorkerHooks;

TEST(StudyExecutor, ThreadCountIsJobsCappedByTheJobCount) {
  EXPECT_EQ(mvdc::studies::worker_count(10, 4), 4);
  EXPECT_EQ(mvdc::studies::worker_count(3, 8), 3);
  EXPECT_EQ(mvdc::studies::worker_count(0, 8), 1);
  EXPECT_EQ(mvdc::studies::worker_count(5, 0), 1);
}

TEST(StudyExecutor, EachWorkerStartsAndEndsOnceOnItsOwnThreadAroundItsJobs) {
  for (int jobs : {1, 3}) {
    SCOPED_TRACE(jobs);
    std::mutex mutex;
    std::vector<std::thread::id> started(3), ended(3);
    std::vector<int> starts(3, 0), ends(3, 0);
    std::vector<int> job_worker(40, -1);
    std::vector<std::thread::id> job_thread(40);
    WorkerHooks hooks;
    hooks.on_start = [&](int w) {
      std::lock_guard<std::mutex> lock(mutex);
      ++starts[static_cast<std::size_t>(w)];
      started[static_cast<std::size_t>(w)] = std::this_thread::get_id();
    };
    hooks.on_end = [&](int w) {
      std::lock_guard<std::mutex> lock(mutex);
      ++ends[static_cast<std::size_t>(w)];
      ended[static_cast<std::size_t>(w)] = std::this_thread::get_id();
    };
    std::size_t finished = 0;
    execute(
        40, jobs,
        [&](std::size_t i, int w) {
          job_worker[i] = w;
          job_thread[i] = std::this_thread::get_id();
          std::this_thread::sleep_for(std::chrono::microseconds(50));
        },
        [&](std::size_t i) { EXPECT_EQ(i, finished++); }, nullptr, hooks);
    EXPECT_EQ(finished, 40u);
    EXPECT_EQ(started[0], std::this_thread::get_id());  // worker 0 is the calling thread
    for (int w = 0; w < 3; ++w) {
      EXPECT_EQ(starts[static_cast<std::size_t>(w)], w < jobs ? 1 : 0);
      EXPECT_EQ(ends[static_cast<std::size_t>(w)], w < jobs ? 1 : 0);
      EXPECT_EQ(started[static_cast<std::size_t>(w)], ended[static_cast<std::size_t>(w)]);
    }
    for (std::size_t i = 0; i < 40; ++i) {
      ASSERT_GE(job_worker[i], 0);
      ASSERT_LT(job_worker[i], jobs);
      EXPECT_EQ(job_thread[i], started[static_cast<std::size_t>(job_worker[i])]);
    }
  }
}

TEST(StudyExecutor, CancelStartsNoNewJobAndFinishesTheStartedOnes) {
  for (int jobs : {1, 2}) {
    SCOPED_TRACE(jobs);
    std::atomic<bool> cancel{false};
    std::vector<std::size_t> finished;
    std::atomic<int> ran{0};
    execute(
        100, jobs,
        [&](std::size_t i, int) {
          ++ran;
          if (i == 10) cancel = true;
          // the other worker's job outlasts job 10's, so it has taken no more when the interrupt comes
          if (i != 10) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        },
        [&](std::size_t i) { finished.push_back(i); }, &cancel);
    if (jobs == 1) {
      EXPECT_EQ(ran.load(), 11);
    }
    EXPECT_GE(ran.load(), 11);
    EXPECT_LT(ran.load(), 100);
    // every job that started is finished, in order
    ASSERT_EQ(finished.size(), static_cast<std::size_t>(ran.load()));
    for (std::size_t i = 0; i < finished.size(); ++i) EXPECT_EQ(finished[i], i);
  }
}

std::string bar_line(long done, long total) { return mvdc::studies::progress_bar(done, total) + " runs"; }

TEST(StudyProgress, OffATerminalALineEveryTenthAndAtTheEnd) {
  testing::internal::CaptureStderr();
  {
    Progress p(true, false);
    p.begin(25, bar_line);
    for (int i = 0; i < 25; ++i) p.step();
    p.redraw();  // not on a terminal: nothing
    p.end();     // no open line: nothing
    p.note("done");
  }
  // a tenth of 25 is 2: every even count, and the last
  std::string expected;
  for (long k = 2; k <= 24; k += 2) expected += bar_line(k, 25) + "\n";
  expected += bar_line(25, 25) + "\n  done\n";
  EXPECT_EQ(testing::internal::GetCapturedStderr(), expected);
  EXPECT_EQ(bar_line(10, 25), "[############                  ] 10/25 runs");
}

TEST(StudyProgress, OnATerminalRedrawnInPlaceAndEndedWhenWhole) {
  testing::internal::CaptureStderr();
  {
    Progress p(true, true);
    p.begin(2, [](long d, long t) { return std::to_string(d) + "/" + std::to_string(t); });
    p.step();
    p.note("a note");  // ends the open line first
    p.step();
    p.begin(
        3, [](long d, long) { return "  " + std::to_string(d) + "%"; }, true);
    p.set(1);
    p.set(1);  // unchanged: not drawn again
    p.end();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "\r1/2\033[K\n  a note\n\r2/2\033[K\n\r  1%\033[K\n");
}

TEST(StudyProgress, DisabledOrTerminalOnlyOffATerminalPrintsNothing) {
  testing::internal::CaptureStderr();
  {
    Progress off(false, true);
    off.begin(1, bar_line);
    off.step();
    off.note("x");
    Progress plain(true, false);
    plain.begin(4, bar_line, true);
    for (int i = 0; i < 4; ++i) plain.step();
    plain.end();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
