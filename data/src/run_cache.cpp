#include <rampart/data/run_cache.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

namespace rampart::data {

std::string fnv1a64_hex(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

namespace {

using json = nlohmann::json;

// JSON has no NaN: a probe sample without particles is stored as null and read back as NaN.
json series(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

std::vector<double> series(const json& a) {
  std::vector<double> v;
  v.reserve(a.size());
  for (const auto& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
  return v;
}

json optional_number(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); }

std::optional<double> optional_number(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

std::filesystem::path entry_path(const std::filesystem::path& dir, const std::string& key) { return dir / (fnv1a64_hex(key) + ".json"); }

// The entry stored under this key, if it is readable and is this key's (the key is kept in the
// file and compared, so a hash collision is a miss).
std::optional<json> read_entry(const std::filesystem::path& dir, const std::string& key) {
  const auto text = read_file_if_readable(entry_path(dir, key));
  if (!text) return std::nullopt;
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::exception&) {
    return std::nullopt;  // written by an interrupted run of an older build: run again
  }
  if (j.value("key", std::string()) != key) return std::nullopt;
  return j;
}

// Marks an entry used for prune(): its modification time is set to now (a filesystem mounted
// noatime keeps no access times). Best effort: an entry that cannot be touched is only pruned sooner.
void mark_used(const std::filesystem::path& dir, const std::string& key) {
  std::error_code ec;
  std::filesystem::last_write_time(entry_path(dir, key), std::filesystem::file_time_type::clock::now(), ec);
}

// An entry's file name: 16 hex digits and .json (entry_path), nothing else in the folder.
bool is_entry_name(const std::string& name) {
  if (name.size() != 21 || name.substr(16) != ".json") return false;
  return std::all_of(name.begin(), name.begin() + 16, [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace

RunCache::RunCache(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw IoError(fmt::format("run cache {}: cannot create the folder: {}", dir_.string(), ec.message()));
}

std::string RunCache::build_tag() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "unknown";
  const auto size = std::filesystem::file_size(exe, ec);
  if (ec) return "unknown";
  const auto mtime = std::filesystem::last_write_time(exe, ec);
  if (ec) return "unknown";
  return fmt::format("{} bytes, mtime {}", size, mtime.time_since_epoch().count());
}

std::optional<design::RunRecord> RunCache::load(const std::string& key) const {
  const auto found = read_entry(dir_, key);
  if (!found || !found->contains("force")) return std::nullopt;  // none, or a failed run's entry
  mark_used(dir_, key);
  const json& j = *found;
  design::RunRecord r;
  const auto& f = j.at("force");
  r.force.t_s = series(f.at("t_s"));
  r.force.total_N = series(f.at("total_N"));
  for (const auto& c : f.at("cell_N")) r.force.cell_N.push_back(series(c));
  r.force.cell_height_m = series(f.at("cell_height_m"));
  for (const auto& p : j.at("probes")) {
    design::ProbeRecord pr;
    pr.name = p.at("name").get<std::string>();
    pr.length_m = p.at("length_m").get<double>();
    pr.t_s = series(p.at("t_s"));
    pr.v_mps = series(p.at("v_mps"));
    pr.h_flow_m = series(p.at("h_flow_m"));
    pr.n_particles = series(p.at("n_particles"));
    pr.mass_kg = series(p.at("mass_kg"));
    r.probes.push_back(std::move(pr));
  }
  r.h_deposit_m = optional_number(j.at("h_deposit_m"));
  r.m_retained_kg = optional_number(j.at("m_retained_kg"));
  r.deposit_bulk_density_kg_per_m3 = optional_number(j.at("deposit_bulk_density_kg_per_m3"));
  r.slope_deg = j.at("slope_deg").get<double>();
  r.g_mps2 = j.at("g_mps2").get<double>();
  r.barrier_width_m = j.at("barrier_width_m").get<double>();
  return r;
}

bool RunCache::contains(const std::string& key) const {
  const auto found = read_entry(dir_, key);
  return found && found->contains("force");
}

RunCache::PruneResult RunCache::prune(std::uintmax_t max_bytes) const {
  struct Entry {
    std::filesystem::path path;
    std::uintmax_t bytes;
    std::filesystem::file_time_type used;
  };
  std::vector<Entry> entries;
  PruneResult out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    std::error_code fe;
    if (!e.is_regular_file(fe) || !is_entry_name(e.path().filename().string())) continue;
    const auto bytes = e.file_size(fe);
    if (fe) continue;
    const auto used = e.last_write_time(fe);
    if (fe) continue;
    entries.push_back({e.path(), bytes, used});
    out.bytes_before += bytes;
  }
  out.entries = entries.size();
  out.bytes_after = out.bytes_before;
  if (out.bytes_before <= max_bytes) return out;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const auto& e : entries) {
    if (out.bytes_after <= max_bytes) break;
    std::error_code re;
    if (std::filesystem::remove(e.path, re)) ++out.removed, out.bytes_after -= e.bytes;
  }
  return out;
}

void RunCache::store(const std::string& key, const design::RunRecord& r) const {
  json cells = json::array();
  for (const auto& c : r.force.cell_N) cells.push_back(series(c));
  json probes = json::array();
  for (const auto& p : r.probes) {
    probes.push_back({{"name", p.name},
                      {"length_m", p.length_m},
                      {"t_s", series(p.t_s)},
                      {"v_mps", series(p.v_mps)},
                      {"h_flow_m", series(p.h_flow_m)},
                      {"n_particles", series(p.n_particles)},
                      {"mass_kg", series(p.mass_kg)}});
  }
  const json j = {{"key", key},
                  {"force",
                   {{"t_s", series(r.force.t_s)},
                    {"total_N", series(r.force.total_N)},
                    {"cell_N", cells},
                    {"cell_height_m", series(r.force.cell_height_m)}}},
                  {"probes", probes},
                  {"h_deposit_m", optional_number(r.h_deposit_m)},
                  {"m_retained_kg", optional_number(r.m_retained_kg)},
                  {"deposit_bulk_density_kg_per_m3", optional_number(r.deposit_bulk_density_kg_per_m3)},
                  {"slope_deg", r.slope_deg},
                  {"g_mps2", r.g_mps2},
                  {"barrier_width_m", r.barrier_width_m}};
  write_file_atomically(entry_path(dir_, key), j.dump());
}

void RunCache::store_failure(const std::string& key, int reruns, const std::string& message) const {
  const json j = {{"key", key}, {"failed", message}, {"reruns", reruns}};
  write_file_atomically(entry_path(dir_, key), j.dump());
}

std::optional<std::string> RunCache::load_failure(const std::string& key, int reruns) const {
  const auto found = read_entry(dir_, key);
  if (!found || !found->contains("failed") || found->value("reruns", -1) < reruns) return std::nullopt;
  mark_used(dir_, key);
  return found->at("failed").get<std::string>();
}

}  // namespace rampart::data
