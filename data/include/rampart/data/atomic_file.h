#pragma once
// Writes go to a temporary file beside the target and are renamed into place, so an
// interrupted or failed write never leaves a half-written file under the target's name.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace rampart::data {

void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The whole file as bytes; IoError naming the file and `what_it_is` ("a validation plan (a TOML
// file of [[row]] tables)") when it cannot be opened or read.
std::string read_file(const std::filesystem::path& path, std::string_view what_it_is = "a file");
// The same, or nothing when the file cannot be opened (a caller with a fallback of its own).
std::optional<std::string> read_file_if_readable(const std::filesystem::path& path);

}  // namespace rampart::data
