#include "runner/plot_queue.h"

#include <algorithm>
#include <exception>

namespace mvdc::sim {

PlotQueue::PlotQueue(int max_running) : max_running_(std::max(1, max_running)) {}

PlotQueue::~PlotQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& w : workers_) w.join();
}

void PlotQueue::submit(std::string label, Job job) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.push_back({submitted_++, std::move(label), std::move(job)});
  // a worker per plot in flight, up to max_running_; idle workers wait for the next one
  if (workers_.size() < static_cast<std::size_t>(max_running_) && workers_.size() < submitted_ - finished_) {
    workers_.emplace_back([this] { work(); });
  }
  changed_.notify_all();
}

void PlotQueue::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
    if (pending_.empty()) return;  // stopping, nothing left
    Entry e = std::move(pending_.front());
    pending_.pop_front();
    lock.unlock();
    std::string note;
    try {
      note = e.job();
    } catch (const std::exception& ex) {
      note = ex.what();
    }
    lock.lock();
    if (!note.empty()) notes_.emplace_back(e.index, e.label + ": " + note);
    ++finished_;
    changed_.notify_all();
  }
}

std::vector<std::string> PlotQueue::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return finished_ == submitted_; });
  std::sort(notes_.begin(), notes_.end());
  std::vector<std::string> out;
  for (auto& n : notes_) out.push_back(std::move(n.second));
  notes_.clear();
  return out;
}

}  // namespace mvdc::sim
