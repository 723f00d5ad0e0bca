#pragma once
// A folder of finished scenario runs, so that diagnoses of several recordings of one scenario —
// or a diagnosis resumed after an interruption — share the runs that do not depend on the
// recording (the ensemble and the signature runs). A run is found by a key naming everything
// that decides it: the scenario text, the mechanism and value applied, the seed and the build
// (not the thread count, on which the engine's results do not depend). The build tag is the
// running executable's size and modification time, so a rebuilt Rampart never reuses the runs
// of another build, and the entries of an old build are never hit again: prune() keeps the folder
// under a size by removing the least recently used (load() marks an entry used).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <rampart/design/run_record.h>

namespace rampart::data {

// FNV-1a 64 of a text, as 16 hex digits (the checksum of scenario and case files in outputs).
std::string fnv1a64_hex(std::string_view text);

class RunCache {
 public:
  explicit RunCache(std::filesystem::path dir);
  // The cached record under this key, if one was stored (the key is kept in the file and
  // compared, so a hash collision is a miss, not a wrong run).
  std::optional<design::RunRecord> load(const std::string& key) const;
  // Whether a record is stored under this key, without marking it used (a plan's count).
  bool contains(const std::string& key) const;
  void store(const std::string& key, const design::RunRecord& record) const;
  // A run that could not be made (it went unstable after `reruns` reruns at smaller steps) is
  // kept too, with the engine's message, so that the next diagnosis does not pay for it again.
  // load_failure finds it only where it was stored after at least `reruns` reruns: a run tried
  // with fewer than are now allowed is tried again.
  void store_failure(const std::string& key, int reruns, const std::string& message) const;
  std::optional<std::string> load_failure(const std::string& key, int reruns) const;
  const std::filesystem::path& dir() const { return dir_; }
  // Removes entries, least recently used first, until the folder's entries take at most
  // `max_bytes`. Another diagnosis reading an entry as it goes runs it afresh, so sharing the
  // folder stays safe. Files that are not entries are left alone.
  struct PruneResult {
    std::size_t entries = 0, removed = 0;
    std::uintmax_t bytes_before = 0, bytes_after = 0;
  };
  PruneResult prune(std::uintmax_t max_bytes) const;
  // Size and modification time of the running executable ("unknown" where it cannot be read).
  static std::string build_tag();

 private:
  std::filesystem::path dir_;
};

}  // namespace rampart::data
