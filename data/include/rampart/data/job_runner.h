#pragma once
// Independent runs (seeds of a design run, the diagnosis's ensembles) go through one job
// runner. The local runner uses the machine's cores: as many jobs at once as there are cores
// (or jobs), each with its share of threads. A cluster runner can implement the same
// interface later. A job's result depends only on its own inputs (the engine gives the same
// result on any thread count, docs/engine.md), so neither the threads a job gets nor the order
// in which jobs finish changes a result.
// Jobs start costliest first (longest-processing-time order), so one long job does not run
// alone on one core at the end of a batch while the others idle; equal-cost jobs left over
// when their number is not a multiple of the cores run last, sharing all the cores.
#include <functional>
#include <string>
#include <vector>

namespace rampart::data {

struct Job {
  std::string name;
  std::function<void(int threads)> run;  // threads: the OpenMP threads this job may use
  double cost = 1.0;                     // relative run time: the costliest start first
};

class JobRunner {
 public:
  virtual ~JobRunner() = default;
  // Runs every job; the first exception a job throws is rethrown after all have stopped.
  virtual void run_all(const std::vector<Job>& jobs) = 0;
  // The thread count each of `jobs` jobs of equal cost gets when they start (the leftover
  // jobs of run_all may get more).
  virtual int threads_per_job(std::size_t jobs) const = 0;
  // The thread count each of `jobs` jobs of equal cost runs on, in job order, leftovers included.
  virtual std::vector<int> threads_by_job(std::size_t jobs) const = 0;
};

class LocalJobRunner final : public JobRunner {
 public:
  explicit LocalJobRunner(int cores);
  void run_all(const std::vector<Job>& jobs) override;
  int threads_per_job(std::size_t jobs) const override;
  std::vector<int> threads_by_job(std::size_t jobs) const override;
  int cores() const { return cores_; }

 private:
  // How many of `jobs` jobs wait for the others and then share every core.
  std::size_t leftover_jobs(std::size_t jobs, bool equal_costs) const;
  int cores_;
};

}  // namespace rampart::data
