#include "framework/recorder_drain.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mvdc {

RecorderDrain::RecorderDrain(Recorder& recorder, const std::string& path, std::chrono::milliseconds period)
    : recorder_(recorder), path_(path), period_(period) {
  if (period.count() <= 0) throw std::invalid_argument("a RecorderDrain needs a period of at least 1 ms");
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  thread_ = std::thread([this] { run(); });
}

RecorderDrain::~RecorderDrain() {
  try {
    stop();
  } catch (...) {  // a destructor does not throw: stop() explicitly to see a write error
  }
}

void RecorderDrain::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_requested_) {
    wake_.wait_for(lock, period_, [this] { return stop_requested_; });
    if (stop_requested_) break;  // the final drain is stop()'s
    lock.unlock();
    recorder_.drain(file_);
    if (std::fflush(file_) != 0) failed_ = true;
    lock.lock();
    ++drains_;
  }
}

void RecorderDrain::stop() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_one();
  thread_.join();
  // the thread has ended: this thread is the drain thread now
  recorder_.drain(file_);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++drains_;
  }
  if (std::fflush(file_) != 0 || recorder_.write_errors() > 0) failed_ = true;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  if (failed_) throw std::runtime_error("writing '" + path_ + "' failed: the log is incomplete");
}

std::uint64_t RecorderDrain::drains() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return drains_;
}

}  // namespace mvdc
