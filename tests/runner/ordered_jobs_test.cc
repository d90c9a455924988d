// sim::run_ordered_jobs (studies/ordered_jobs.h): jobs that may throw, finished in job order,
// as `mvdc design` and `mvdc stability-map --simulate` run them.
#include "studies/ordered_jobs.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

using mvdc::sim::run_ordered_jobs;

TEST(OrderedJobs, FinishesEveryJobInOrderOnAnyThreadCount) {
  for (int jobs : {1, 2, 4}) {
    SCOPED_TRACE(jobs);
    std::vector<std::size_t> finished;
    std::vector<int> squares(30, 0);
    const bool whole = run_ordered_jobs(
        squares.size(), jobs,
        [&](std::size_t i) {
          // later jobs end first: the order is the finishing's, not the threads'
          std::this_thread::sleep_for(std::chrono::microseconds(30 * (30 - i)));
          squares[i] = static_cast<int>(i * i);
        },
        [&](std::size_t i) {
          EXPECT_EQ(squares[i], static_cast<int>(i * i));
          finished.push_back(i);
        });
    EXPECT_TRUE(whole);
    ASSERT_EQ(finished.size(), 30u);
    for (std::size_t i = 0; i < finished.size(); ++i) EXPECT_EQ(finished[i], i);
  }
}

TEST(OrderedJobs, RethrowsTheLowestNumberedFailureAndSkipsTheFailedJobs) {
  for (int jobs : {1, 3}) {
    SCOPED_TRACE(jobs);
    std::vector<std::size_t> finished;
    std::atomic<int> started{0};
    try {
      run_ordered_jobs(
          40, jobs,
          [&](std::size_t i) {
            ++started;
            if (i == 5 || i == 6) throw std::runtime_error("job " + std::to_string(i));
          },
          [&](std::size_t i) { finished.push_back(i); });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "job 5");  // job 5 started before job 6: both ran, the lower one is thrown
    }
    // jobs 0..4 finished in order; no job starts once one has thrown, beyond those already running
    ASSERT_GE(finished.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(finished[i], i);
    for (std::size_t i : finished) EXPECT_TRUE(i != 5 && i != 6) << i;
    EXPECT_LE(started.load(), 6 + jobs);
    if (jobs == 1) {
      EXPECT_EQ(started.load(), 6);
    }
  }
}

TEST(OrderedJobs, StartsNoJobOnceCancelled) {
  std::atomic<bool> cancel{false};
  std::vector<std::size_t> ran, finished;
  const bool whole = run_ordered_jobs(
      10, 1,
      [&](std::size_t i) {
        ran.push_back(i);
        if (i == 3) cancel = true;
      },
      [&](std::size_t i) { finished.push_back(i); }, &cancel);
  EXPECT_FALSE(whole);
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1, 2, 3}));
}

}  // namespace
