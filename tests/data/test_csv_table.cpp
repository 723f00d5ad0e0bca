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
  // A semicolon or tab export: the header is read as one column, and the message says why.
  CHECK(message_of([] { CsvTable::parse("t_s;F_total_N\n0.001;1\n", "semi.csv"); }).find("semi.csv:1: header 't_s;F_total_N' is one column; allowed: fields separated by commas") !=
        std::string::npos);
  CHECK(message_of([] { CsvTable::parse("t_s\tF_total_N\n0.001\t1\n", "tab.csv"); }).find("tab.csv:1: header") != std::string::npos);
  CHECK(message_of([&] { t.column("v_mps"); }).find("separated by commas") == std::string::npos);
}

TEST_CASE("CSV: a spreadsheet's byte-order mark and CRLF line ends are read as plain text") {
  const auto t = CsvTable::parse("\xEF\xBB\xBFt_s,F_total_N\r\n0.001,1.5\r\n0.002,2\r\n", "excel.csv");
  CHECK(t.column("t_s") == 0);
  CHECK(t.rows() == 2);
  CHECK(t.number(1, 1) == 2.0);
}
