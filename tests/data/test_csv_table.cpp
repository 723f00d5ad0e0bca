#include <doctest/doctest.h>
#include <rampart/data/csv_table.h>
#include <rampart/engine/error.h>

using namespace rampart;
using namespace rampart::data;

namespace {
std::string message_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("CSV: header, comments, numbers") {
  const auto t = CsvTable::parse("# a comment\nt_s,F_total_N\n0.001, 1.5\n\n0.002,2\n", "lab.csv");
  CHECK(t.rows() == 2);
  CHECK(t.column("F_total_N") == 1);
  CHECK(t.number(0, 1) == 1.5);
  CHECK(t.where(1, 1) == "lab.csv:5:7");
}

TEST_CASE("CSV errors name file, line and column, the value and what is allowed") {
  const auto t = CsvTable::parse("t_s,F_total_N\n0.001,abc\n", "lab.csv");
  const auto m = message_of([&] { t.number(0, 1); });
  CHECK(m.find("lab.csv:2:7") != std::string::npos);
  CHECK(m.find("'abc'") != std::string::npos);
  CHECK(m.find("finite decimal number") != std::string::npos);
  CHECK(message_of([] { CsvTable::parse("a,b\n1,2,3\n", "x.csv"); }).find("x.csv:2:1: row has 3 fields") !=
        std::string::npos);
  CHECK(message_of([] { CsvTable::parse("", "empty.csv"); }).find("empty.csv: no header") != std::string::npos);
  CHECK(message_of([&] { t.column("v_mps"); }).find("missing column 'v_mps'") != std::string::npos);
  CHECK(message_of([] { CsvTable::parse("a,,b\n", "h.csv"); }).find("h.csv:1:3") != std::string::npos);
  // A semicolon export: the message says why no column matched.
  const auto semi = CsvTable::parse("t_s;F_total_N\n0.001;1\n", "semi.csv");
  CHECK(message_of([&] { semi.column("t_s"); }).find("separated by commas") != std::string::npos);
  CHECK(message_of([&] { t.column("v_mps"); }).find("separated by commas") == std::string::npos);
}
