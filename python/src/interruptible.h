// Long C++ work (a run, a sweep) that Ctrl-C can stop: the work runs on a worker thread with a
// cancel flag while the calling thread, GIL released, lets Python check its signals every 50 ms.
// A KeyboardInterrupt (or any error a signal handler raises) sets the flag, waits for the worker
// to stop at its next control step and is then raised in Python. Other errors of the work are
// rethrown as they are.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include <pybind11/pybind11.h>

namespace mvdc::python {

template <typename Work>
auto run_interruptible(Work work) -> decltype(work(static_cast<const std::atomic<bool> *>(nullptr))) {
  using Result = decltype(work(static_cast<const std::atomic<bool> *>(nullptr)));
  std::atomic<bool> cancel{false};
  Result result{};
  std::exception_ptr error;
  bool done = false;
  std::mutex mutex;
  std::condition_variable finished;
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;  // the signal handler's error
  {
    pybind11::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result = work(&cancel);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      lock.unlock();
      if (type) continue;  // cancelled: wait for the worker
      pybind11::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Fetch(&type, &value, &traceback);
        cancel.store(true);
      }
    }
    worker.join();
  }
  if (type) {
    PyErr_Restore(type, value, traceback);
    throw pybind11::error_already_set();
  }
  if (error) std::rethrow_exception(error);
  return result;
}

}  // namespace mvdc::python
