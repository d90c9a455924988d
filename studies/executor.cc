#include "studies/executor.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mvdc::studies {

int worker_count(std::size_t count, int jobs) {
  return static_cast<int>(std::clamp<std::size_t>(count, 1, static_cast<std::size_t>(std::max(1, jobs))));
}

void execute(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work,
             const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel,
             const WorkerHooks& hooks) {
  std::vector<char> done(count, 0);
  std::size_t next_job = 0, next_finish = 0;
  std::mutex mutex;
  auto worker = [&](int w) {
    if (hooks.on_start) hooks.on_start(w);
    while (true) {
      std::size_t k;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next_job >= count || (cancel && cancel->load())) break;
        k = next_job++;
      }
      work(k, w);
      std::lock_guard<std::mutex> lock(mutex);
      done[k] = 1;
      while (next_finish < count && done[next_finish]) finish(next_finish++);
    }
    if (hooks.on_end) hooks.on_end(w);
  };
  const int threads = worker_count(count, jobs);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
}

bool execute_throwing(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work,
                      const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel,
                      const WorkerHooks& hooks) {
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> failures(count);
  std::vector<char> ran(count, 0);
  execute(
      count, jobs,
      [&](std::size_t i, int w) {
        if (cancel && cancel->load()) {
          stop = true;
          return;
        }
        try {
          work(i, w);
          ran[i] = 1;
        } catch (...) {
          failures[i] = std::current_exception();
          stop = true;
        }
      },
      [&](std::size_t i) {
        if (ran[i]) finish(i);
      },
      &stop, hooks);
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  return !(cancel && cancel->load());
}

}  // namespace mvdc::studies
