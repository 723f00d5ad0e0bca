#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

using namespace rampart;
namespace fs = std::filesystem;

TEST_CASE("atomic writes replace the file whole and leave no temporary behind") {
  const auto dir = fs::temp_directory_path() / "rampart-atomic-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto path = dir / "out.csv";
  data::write_file_atomically(path, "a,b\n1,2\n");
  data::write_file_atomically(path, "a,b\n3,4\n");
  CHECK(data::read_file(path) == "a,b\n3,4\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 1);
  CHECK_THROWS_AS(data::write_file_atomically(dir / "missing" / "x.csv", "x"), IoError);
  fs::remove_all(dir);
}

TEST_CASE("reading a whole file: bytes as written, a clear error naming the file when it cannot be read") {
  const auto dir = fs::temp_directory_path() / "rampart-read-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bytes("t_s,F_N\r\n0,1\n\0x", 15);  // CR, NUL: no text-mode translation
  data::write_file_atomically(dir / "in.csv", bytes);
  CHECK(data::read_file(dir / "in.csv") == bytes);
  CHECK(data::read_file_if_readable(dir / "in.csv").value() == bytes);
  CHECK_FALSE(data::read_file_if_readable(dir / "none.csv").has_value());
  CHECK_FALSE(data::read_file_if_readable(dir).has_value());
  CHECK_THROWS_WITH_AS(data::read_file(dir / "none.csv", "the recording"), doctest::Contains("none.csv: cannot read the recording"),
                       IoError);
  CHECK_THROWS_WITH_AS(data::read_file(dir, "the recording"), doctest::Contains("is a directory, not the recording"), IoError);
  fs::remove_all(dir);
}
