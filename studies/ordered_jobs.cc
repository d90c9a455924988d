#include "studies/ordered_jobs.h"

#include "studies/executor.h"

namespace mvdc::sim {

void run_ordered(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel) {
  studies::execute(
      count, jobs, [&](std::size_t i, int) { work(i); }, finish, cancel);
}

bool run_ordered_jobs(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                      const std::function<void(std::size_t)>& finish, const std::atomic<bool>* cancel) {
  return studies::execute_throwing(
      count, jobs, [&](std::size_t i, int) { work(i); }, finish, cancel);
}

}  // namespace mvdc::sim
