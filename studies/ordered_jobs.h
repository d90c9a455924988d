// Independent jobs on a small pool of threads, finished in job order (`mvdc run`, `mvdc test`):
// whatever a job prints or collects goes in its `finish`, which runs for job i after it has run
// for every earlier job, one job at a time, so the output does not depend on the thread count.
// Both are the study engine's executor (studies/executor.h) for jobs that need no worker index.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace mvdc::sim {

/// Runs work(i) for every i in [0, count) on min(jobs, count) threads (the calling thread is one
/// of them) and finish(i) in order of i, as soon as job i and every job before it are done;
/// finish never runs on two threads at once. Once `cancel` is set no new job starts: the running
/// ones end, and finish runs for the jobs up to the first that never started. work and finish
/// must not throw.
void run_ordered(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel = nullptr);

/// run_ordered for jobs that may throw (`mvdc design`, `mvdc stability-map`): once a job throws or
/// `cancel` is set no new job starts; finish(i) runs in order for every job that completed (up to
/// the first that never started); the lowest-numbered job's exception is rethrown once the running
/// jobs end. Returns false when `cancel` was set. finish must not throw.
bool run_ordered_jobs(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                      const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel = nullptr);

}  // namespace mvdc::sim
