#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <rampart/data/job_runner.h>
#include <rampart/engine/error.h>

using namespace rampart;

TEST_CASE("the local job runner starts the costliest jobs first, shares the cores and gives leftover runs every core") {
  data::LocalJobRunner one(1);
  std::vector<std::string> started;
  std::vector<data::Job> jobs;
  for (const auto& [name, cost] : std::vector<std::pair<std::string, double>>{{"a", 1.0}, {"clumps", 5.5}, {"b", 1.0}, {"c", 2.0}}) {
    jobs.push_back({name, [&started, n = name](int threads) {
                      CHECK(threads == 1);
                      started.push_back(n);
                    },
                    cost});
  }
  one.run_all(jobs);
  CHECK(started == std::vector<std::string>{"clumps", "c", "a", "b"});  // equal costs keep their order

  data::LocalJobRunner two(2);
  CHECK(two.threads_per_job(1) == 2);  // one job gets both cores
  CHECK(two.threads_per_job(5) == 1);  // two at a time, one core each

  // Three equal runs on two cores: two at a time on one core each, then the third on both,
  // after the first two have ended (no core idles beside it). With unequal costs no job waits.
  std::mutex m;
  std::vector<std::pair<std::string, int>> log;  // (event, threads)
  int running = 0, most_running = 0;
  const auto logged = [&](std::string name) {
    return [&, name](int threads) {
      {
        std::lock_guard lock(m);
        log.emplace_back(name, threads);
        most_running = std::max(most_running, ++running);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      std::lock_guard lock(m);
      --running;
      log.emplace_back(name + " end", threads);
    };
  };
  two.run_all({{"s1", logged("s1"), 1.0}, {"s2", logged("s2"), 1.0}, {"s3", logged("s3"), 1.0}});
  REQUIRE(log.size() == 6);
  CHECK(most_running == 2);
  CHECK(log.back() == std::pair<std::string, int>{"s3 end", 2});
  CHECK(log[4] == std::pair<std::string, int>{"s3", 2});  // started after both others ended
  for (int k = 0; k < 4; ++k) CHECK(log[static_cast<std::size_t>(k)].second == 1);
  CHECK(two.threads_by_job(3) == std::vector<int>{1, 1, 2});  // the plan says what the run gave
  CHECK(two.threads_by_job(4) == std::vector<int>{1, 1, 1, 1});
  CHECK(two.threads_by_job(1) == std::vector<int>{2});
  CHECK(data::LocalJobRunner(3).threads_by_job(4) == std::vector<int>{1, 1, 1, 3});
  CHECK(data::LocalJobRunner(3).threads_by_job(5) == std::vector<int>{1, 1, 1, 1, 1});  // two left: 1 thread each, no gain
  log.clear();
  two.run_all({{"long", logged("long"), 2.0}, {"a", logged("a"), 1.0}, {"b", logged("b"), 1.0}});
  for (const auto& e : log) CHECK(e.second == 1);

  std::vector<data::Job> failing{{"ok", [](int) {}, 1.0}, {"bad", [](int) { throw std::runtime_error("run failed"); }, 1.0}};
  CHECK_THROWS_WITH(one.run_all(failing), "run failed");
}

TEST_CASE("the local job runner runs every job once, shares the cores and rethrows a job's error") {
  data::LocalJobRunner runner(2);
  CHECK(runner.threads_per_job(1) == 2);
  CHECK(runner.threads_per_job(3) == 1);
  std::atomic<int> sum{0}, threads_seen{0};
  std::vector<data::Job> jobs;
  for (int k = 1; k <= 5; ++k) jobs.push_back({"job", [&, k](int t) { sum += k, threads_seen += t; }});
  runner.run_all(jobs);
  CHECK(sum == 15);
  CHECK(threads_seen == 6);  // four side by side on one core each, the fifth alone on both
  jobs.push_back({"bad", [](int) { throw PhysicsError("unstable"); }});
  CHECK_THROWS_WITH_AS(runner.run_all(jobs), "unstable", PhysicsError);
}
