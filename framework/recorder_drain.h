// RecorderDrain: the drain thread of a Recorder (framework/recorder.h). It owns a thread that
// drains the recorder into a CSV file every `period`, flushing the file after each drain (a crash
// keeps what was drained), until stop(): then a final drain takes what is left and the file is
// closed. Not real-time itself (it formats, writes and waits on a condition variable); the control
// thread never waits for it.
//
//   Recorder recorder(columns, 4096);
//   RecorderDrain drain(recorder, "loop.csv", std::chrono::milliseconds(10));  // the thread starts
//   ... the control loop records ...
//   drain.stop();  // or the destructor
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include "framework/recorder.h"

namespace mvdc {

class RecorderDrain {
 public:
  /// Creates (truncates) `path` and starts the thread. Throws std::runtime_error when the file
  /// cannot be written, std::invalid_argument for a period that is not positive.
  RecorderDrain(Recorder& recorder, const std::string& path, std::chrono::milliseconds period);
  ~RecorderDrain();  ///< stop()
  RecorderDrain(const RecorderDrain&) = delete;
  RecorderDrain& operator=(const RecorderDrain&) = delete;

  /// Stops the thread, drains what is left, closes the file. Idempotent. Throws std::runtime_error
  /// when a write or the close failed (not from the destructor).
  void stop();

  /// Drains done by the thread so far (the final one included), for a test or a progress line.
  std::uint64_t drains() const;

 private:
  void run();

  Recorder& recorder_;
  std::string path_;
  std::chrono::milliseconds period_;
  std::FILE* file_ = nullptr;
  mutable std::mutex mutex_;  // guards stop_requested_ and drains_ (drain thread and stop(); never the recorder)
  std::condition_variable wake_;
  bool stop_requested_ = false;
  bool failed_ = false;
  std::uint64_t drains_ = 0;
  std::thread thread_;
};

}  // namespace mvdc
