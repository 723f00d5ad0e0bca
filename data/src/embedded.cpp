#include <rampart/data/embedded.h>

#include <algorithm>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

namespace rampart::data {

std::optional<std::string_view> find_embedded(std::string_view path) {
  for (const auto& f : embedded_files()) {
    if (f.path == path) return f.content;
  }
  return std::nullopt;
}

std::vector<std::string> embedded_names(std::string_view folder, std::string_view extension) {
  const std::string prefix = std::string(folder) + "/";
  std::vector<std::string> names;
  for (const auto& f : embedded_files()) {
    if (f.path.starts_with(prefix) && f.path.ends_with(extension)) {
      names.emplace_back(f.path.substr(prefix.size(), f.path.size() - prefix.size() - extension.size()));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

InputText read_embedded_or_file(std::string_view name_or_path, std::string_view folder, std::string_view extension,
                                std::string_view what, std::string_view kind_of_thing) {
  const std::string embedded_path = fmt::format("{}/{}{}", folder, name_or_path, extension);
  if (auto content = find_embedded(embedded_path)) return {std::string(*content), "embedded:" + embedded_path, {}};
  const std::filesystem::path path(name_or_path);
  auto text = read_file_if_readable(path);
  if (!text) {
    throw InputError(fmt::format("{} {}: neither an embedded {} ({}) nor a readable file", what, name_or_path, kind_of_thing,
                                 fmt::join(embedded_names(folder, extension), ", ")));
  }
  return {std::move(*text), path.string(), path.parent_path()};
}

}  // namespace rampart::data
