// Plots drawn while the next case runs: gnuplot is a separate process, so a plot and the next
// case's simulation use two cores. At most `max_running` plots are drawn at a time.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mvdc::sim {

class PlotQueue {
 public:
  /// One plot: draws it and returns why it was not drawn ("" when it was).
  using Job = std::function<std::string()>;

  explicit PlotQueue(int max_running);
  ~PlotQueue();  ///< waits for every submitted plot
  PlotQueue(const PlotQueue&) = delete;
  PlotQueue& operator=(const PlotQueue&) = delete;

  /// Queues a plot; `label` names it in the notes (e.g. the case).
  void submit(std::string label, Job job);
  /// Waits until every submitted plot is drawn; the notes of those that were not, in submission
  /// order, as "label: why".
  std::vector<std::string> wait();

 private:
  struct Entry {
    std::size_t index;
    std::string label;
    Job job;
  };
  void work();

  int max_running_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Entry> pending_;
  std::vector<std::pair<std::size_t, std::string>> notes_;
  std::vector<std::thread> workers_;
  std::size_t submitted_ = 0, finished_ = 0;
  bool stopping_ = false;
};

}  // namespace mvdc::sim
