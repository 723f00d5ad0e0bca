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

std::size_t LocalJobRunner::leftover_jobs(std::size_t jobs, bool equal_costs) const {
  // Jobs of equal cost whose number is not a multiple of the cores: the last ones would run
  // one core each beside idle cores, so they wait for the others and share every core (3 runs
  // on 2 cores: T + T/s₂ instead of 2T, s₂ the engine's speed-up on two threads). The engine
  // gives the same result on any thread count, so this changes no result. With unequal costs
  // the others do not end together and the wait could idle a core for longer.
  const std::size_t cores = static_cast<std::size_t>(cores_);
  const std::size_t tail = jobs > cores && equal_costs ? jobs % cores : 0;
  return tail > 0 && threads_per_job(tail) >= 2 ? tail : 0;  // else they would gain no thread by waiting
}

std::vector<int> LocalJobRunner::threads_by_job(std::size_t jobs) const {
  const std::size_t tail = leftover_jobs(jobs, true);
  std::vector<int> threads(jobs - tail, threads_per_job(jobs - tail));
  threads.resize(jobs, threads_per_job(tail));
  return threads;
}

void LocalJobRunner::run_all(const std::vector<Job>& jobs) {
  if (jobs.empty()) return;
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  const std::size_t cores = static_cast<std::size_t>(cores_);
  const bool equal_costs = std::all_of(jobs.begin(), jobs.end(), [&](const Job& j) { return j.cost == jobs.front().cost; });
  const std::size_t tail = leftover_jobs(jobs.size(), equal_costs);
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  // Runs order[begin, end) on as many workers as there are cores or jobs, each job with its
  // share of the cores.
  const auto run_range = [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    const int threads = threads_per_job(count);
    const std::size_t workers = std::min(count, cores);
    std::atomic<std::size_t> next{begin};
    const auto work = [&] {
      for (std::size_t i = next++; i < end; i = next++) {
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
  };
  run_range(0, jobs.size() - tail);
  if (tail > 0 && !failed) run_range(jobs.size() - tail, jobs.size());
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace rampart::data
