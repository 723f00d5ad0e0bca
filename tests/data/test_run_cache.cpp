#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>
#include <rampart/data/run_cache.h>

using namespace rampart;
namespace fs = std::filesystem;

TEST_CASE("the run cache gives back the record stored under a key, bit for bit, and nothing under another key") {
  const auto dir = fs::temp_directory_path() / "rampart-run-cache-test";
  fs::remove_all(dir);
  const data::RunCache cache(dir);
  design::RunRecord r;
  r.force.t_s = {0.001, 0.002, 0.003};
  r.force.total_N = {0.1, 1.0 / 3.0, 2.5e-17};
  r.force.cell_N = {{0.05, 0.2, 0.0}, {0.05, 1.0 / 3.0 - 0.2, 2.5e-17}};
  r.force.cell_height_m = {0.01, 0.03};
  design::ProbeRecord p;
  p.name = "approach";
  p.length_m = 0.1;
  p.t_s = {0.001, 0.002};
  p.v_mps = {std::numeric_limits<double>::quiet_NaN(), 1.25};  // no particles in the first sample
  p.h_flow_m = {0.0, 0.0123456789012345};
  p.n_particles = {0, 17};
  p.mass_kg = {0.0, 0.0042};
  r.probes.push_back(p);
  r.h_deposit_m = 0.0421;
  r.slope_deg = 35.0;
  r.barrier_width_m = 0.2;
  cache.store("build x | scenario 1 | as given | seed 1", r);

  CHECK_FALSE(cache.load("build x | scenario 1 | as given | seed 2"));
  const auto back = cache.load("build x | scenario 1 | as given | seed 1");
  REQUIRE(back);
  CHECK(back->force.t_s == r.force.t_s);
  CHECK(back->force.total_N == r.force.total_N);  // exact: doubles round-trip through the JSON
  CHECK(back->force.cell_N == r.force.cell_N);
  CHECK(back->force.cell_height_m == r.force.cell_height_m);
  REQUIRE(back->probes.size() == 1);
  CHECK(std::isnan(back->probes[0].v_mps[0]));
  CHECK(back->probes[0].v_mps[1] == 1.25);
  CHECK(back->probes[0].h_flow_m == p.h_flow_m);
  CHECK(back->probes[0].name == "approach");
  CHECK(back->h_deposit_m == r.h_deposit_m);
  CHECK_FALSE(back->m_retained_kg);
  CHECK(back->slope_deg == 35.0);
  CHECK(data::RunCache::build_tag() != "unknown");
  fs::remove_all(dir);
}

TEST_CASE("a failed run is kept with its message, found only by a diagnosis that allows no more reruns than were tried") {
  const auto dir = fs::temp_directory_path() / "rampart-run-cache-failure-test";
  fs::remove_all(dir);
  const data::RunCache cache(dir);
  const std::string key = "build x | scenario 1 | polydispersity 0.5 | seed 2";
  cache.store_failure(key, 1, "DEM run unstable at t = 0.31 s");
  CHECK_FALSE(cache.load(key));  // not a record
  CHECK(cache.load_failure(key, 0) == "DEM run unstable at t = 0.31 s");
  CHECK(cache.load_failure(key, 1) == "DEM run unstable at t = 0.31 s");
  CHECK_FALSE(cache.load_failure(key, 2));  // more reruns allowed now: try again
  CHECK_FALSE(cache.load_failure("build x | scenario 1 | polydispersity 0.5 | seed 3", 0));
  design::RunRecord r;
  r.force.t_s = {0.001, 0.002};
  r.force.total_N = {0.0, 1.0};
  r.force.cell_N = {{0.0, 1.0}};
  r.force.cell_height_m = {0.01};
  cache.store(key, r);  // made after all, with more reruns: the record replaces the failure
  CHECK(cache.load(key));
  CHECK_FALSE(cache.load_failure(key, 0));
  fs::remove_all(dir);
}

TEST_CASE("prune keeps the folder under its cap by removing the least recently used entries, a load marking one used") {
  const auto dir = fs::temp_directory_path() / "rampart-run-cache-prune-test";
  fs::remove_all(dir);
  const data::RunCache cache(dir);
  design::RunRecord r;
  r.force.t_s = {0.001, 0.002};
  r.force.total_N = {0.5, 1.5};
  const std::vector<std::string> keys{"k | seed 1", "k | seed 2", "k | seed 3"};
  for (const auto& k : keys) cache.store(k, r);
  // Stored one after another, then aged so that seed 1 is the oldest; a load makes seed 1 the newest.
  const auto now = fs::file_time_type::clock::now();
  int age_s = 300;
  for (const auto& e : fs::directory_iterator(dir)) {
    fs::last_write_time(e.path(), now - std::chrono::seconds(age_s));
    age_s -= 100;
  }
  std::vector<std::pair<fs::file_time_type, std::string>> by_age;
  for (const auto& k : keys) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string() == data::fnv1a64_hex(k) + ".json") by_age.emplace_back(fs::last_write_time(e.path()), k);
    }
  }
  std::sort(by_age.begin(), by_age.end());
  REQUIRE(by_age.size() == 3);
  const std::string oldest = by_age[0].second, middle = by_age[1].second, newest = by_age[2].second;
  CHECK(cache.contains(oldest));  // contains does not mark it used
  std::ofstream(dir / "notes.txt") << "not an entry: never removed, not counted\n";

  const auto all = cache.prune(std::numeric_limits<std::uintmax_t>::max());
  CHECK(all.entries == 3);
  CHECK(all.removed == 0);
  const std::uintmax_t one = all.bytes_before / 3;
  CHECK(all.bytes_before == 3 * one);  // three entries of one record, the same size

  REQUIRE(cache.load(oldest));  // now the most recently used
  const auto p = cache.prune(2 * one);
  CHECK(p.removed == 1);
  CHECK(p.bytes_after == 2 * one);
  CHECK(cache.contains(oldest));
  CHECK_FALSE(cache.contains(middle));  // the least recently used once the oldest was loaded
  CHECK(cache.contains(newest));
  CHECK(fs::exists(dir / "notes.txt"));
  fs::remove_all(dir);
}
