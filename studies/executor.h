// The study engine's executor: the one pool of threads that runs a study's jobs (`mvdc run`,
// `sweep`, `stability-map --simulate`, `test`, `design` and Python's calls of them). Jobs are
// numbered; whatever a job prints or collects goes in its `finish`, which runs for job i after it
// has run for every earlier job, one job at a time, so the output does not depend on the thread
// count. An interrupt (`cancel`) starts no new job and keeps what finished.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace mvdc::studies {

/// What each worker thread does before its first job and after its last (e.g. parse the scenario
/// once per thread, free what it parsed on that thread). Worker 0 is the calling thread; its
/// on_start runs after the other threads have been started.
struct WorkerHooks {
  std::function<void(int worker)> on_start = {};
  std::function<void(int worker)> on_end = {};
};

/// The number of worker threads execute uses for `count` jobs and --jobs `jobs`: min(jobs, count),
/// at least 1.
int worker_count(std::size_t count, int jobs);

/// Runs work(i, worker) for every i in [0, count) on worker_count(count, jobs) threads (the
/// calling thread is worker 0) and finish(i) in order of i, as soon as job i and every job before
/// it are done; finish never runs on two threads at once. Jobs start in order of i. Once `cancel`
/// is set no new job starts: the running ones end, and finish runs for the jobs up to the first
/// that never started. work and finish must not throw.
void execute(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work,
             const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel = nullptr,
             const WorkerHooks& hooks = {});

/// execute for jobs that may throw: once a job throws or `cancel` is set no new job starts;
/// finish(i) runs in order for every job that completed (up to the first that never started); the
/// lowest-numbered job's exception is rethrown once the running jobs end. Returns false when
/// `cancel` was set. finish must not throw.
bool execute_throwing(std::size_t count, int jobs, const std::function<void(std::size_t, int)>& work,
                      const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel = nullptr,
                      const WorkerHooks& hooks = {});

}  // namespace mvdc::studies
