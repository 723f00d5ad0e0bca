#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <rampart/data/job_runner.h>

using namespace rampart;

TEST_CASE("the local job runner starts the costliest jobs first and shares the cores") {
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

  const data::LocalJobRunner two(2);
  CHECK(two.threads_per_job(1) == 2);  // one job gets both cores
  CHECK(two.threads_per_job(5) == 1);  // two at a time, one core each

  std::vector<data::Job> failing{{"ok", [](int) {}, 1.0}, {"bad", [](int) { throw std::runtime_error("run failed"); }, 1.0}};
  CHECK_THROWS_WITH(one.run_all(failing), "run failed");
}
