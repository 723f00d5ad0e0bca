#include <rampart/data/job_runner.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace rampart::data {

LocalJobRunner::LocalJobRunner(int cores) : cores_(std::max(1, cores)) {}

int LocalJobRunner::threads_per_job(std::size_t jobs) const {
  if (jobs == 0) return cores_;
  const int concurrent = static_cast<int>(std::min<std::size_t>(jobs, static_cast<std::size_t>(cores_)));
  return std::max(1, cores_ / concurrent);
}

void LocalJobRunner::run_all(const std::vector<Job>& jobs) {
  if (jobs.empty()) return;
  const int threads = threads_per_job(jobs.size());
  const std::size_t workers = std::min<std::size_t>(jobs.size(), static_cast<std::size_t>(cores_));
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      if (failed) return;  // a failed job ends the batch: its result is needed
      try {
        jobs[order[i]].run(threads);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  if (workers == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace rampart::data
