#include <rampart/data/atomic_file.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <rampart/engine/error.h>
#include <unistd.h>

namespace rampart::data {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw IoError(fmt::format("{}: cannot write: directory '{}' does not exist", path.string(), dir.string()));
  }
  auto tmp = path;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(fmt::format("{}: cannot open for writing", tmp.string()));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw IoError(fmt::format("{}: write failed (disk full?)", path.string()));
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw IoError(fmt::format("{}: cannot move the finished file into place: {}", path.string(), ec.message()));
  }
}

std::optional<std::string> read_file_if_readable(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;  // opens on Linux, reads as empty
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(buffer).str();
}

std::string read_file(const std::filesystem::path& path, std::string_view what_it_is) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw IoError(fmt::format("{}: is a directory, not {}", path.string(), what_it_is));
  }
  auto text = read_file_if_readable(path);
  if (!text) throw IoError(fmt::format("{}: cannot read {}", path.string(), what_it_is));
  return std::move(*text);
}

}  // namespace rampart::data
