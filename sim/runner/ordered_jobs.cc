#include "sim/runner/ordered_jobs.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mvdc::sim {

void run_ordered(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel) {
  std::vector<char> done(count, 0);
  std::size_t next_job = 0, next_finish = 0;
  std::mutex mutex;
  auto worker = [&] {
    while (true) {
      std::size_t k;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next_job >= count || (cancel && cancel->load())) return;
        k = next_job++;
      }
      work(k);
      std::lock_guard<std::mutex> lock(mutex);
      done[k] = 1;
      while (next_finish < count && done[next_finish]) finish(next_finish++);
    }
  };
  const int threads = static_cast<int>(std::clamp<std::size_t>(count, 1, static_cast<std::size_t>(std::max(1, jobs))));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

bool run_ordered_jobs(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                      const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel) {
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> failures(count);
  std::vector<char> ran(count, 0);
  run_ordered(
      count, jobs,
      [&](std::size_t i) {
        if (cancel && cancel->load()) {
          stop = true;
          return;
        }
        try {
          work(i);
          ran[i] = 1;
        } catch (...) {
          failures[i] = std::current_exception();
          stop = true;
        }
      },
      [&](std::size_t i) {
        if (ran[i]) finish(i);
      },
      &stop);
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  return !(cancel && cancel->load());
}

}  // namespace mvdc::sim
