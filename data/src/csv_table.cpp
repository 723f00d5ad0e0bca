#include <rampart/data/csv_table.h>

#include <charconv>
#include <cmath>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

namespace rampart::data {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

CsvTable CsvTable::parse(std::string_view text, std::string source) {
  CsvTable t;
  t.source_ = std::move(source);
  // A spreadsheet's UTF-8 export starts with a byte-order mark, which would stick to the first
  // column's name.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto eol = text.find('\n', pos);
    std::string_view line = text.substr(pos, eol == std::string_view::npos ? text.size() - pos : eol - pos);
    pos = eol == std::string_view::npos ? text.size() + 1 : eol + 1;
    ++line_no;
    if (trim(line).empty() || trim(line).front() == '#') continue;
    std::vector<std::string> fields;
    std::vector<std::size_t> columns;
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      const auto field = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
      columns.push_back(start + 1);
      fields.emplace_back(trim(field));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (t.header_.empty()) {
      // A spreadsheet export with another separator reads as one column named after the whole
      // header; every table Rampart reads has at least two columns.
      if (fields.size() == 1 && (fields.front().find(';') != std::string::npos || fields.front().find('\t') != std::string::npos)) {
        throw InputError(fmt::format("{}:{}: header '{}' is one column; allowed: fields separated by commas, not ';' or tabs",
                                     t.source_, line_no, fields.front()));
      }
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty()) {
          throw InputError(fmt::format("{}:{}:{}: empty column name in the header", t.source_, line_no, columns[c]));
        }
      }
      t.header_ = std::move(fields);
      t.header_columns_ = std::move(columns);
      t.header_line_ = line_no;
      continue;
    }
    if (fields.size() != t.header_.size()) {
      throw InputError(fmt::format("{}:{}:1: row has {} fields, the header has {} ({})", t.source_, line_no,
                                   fields.size(), t.header_.size(), fmt::join(t.header_, ",")));
    }
    t.cells_.push_back(std::move(fields));
    t.cell_columns_.push_back(std::move(columns));
    t.lines_.push_back(line_no);
  }
  if (t.header_.empty()) throw InputError(fmt::format("{}: no header row (the file is empty)", t.source_));
  return t;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  return parse(read_file(path, "this CSV table"), path.string());
}

std::optional<std::size_t> CsvTable::find_column(std::string_view name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return c;
  }
  return std::nullopt;
}

std::size_t CsvTable::column(std::string_view name) const {
  if (auto c = find_column(name)) return *c;
  throw InputError(fmt::format("{}:{}: missing column '{}'; the header has: {}", source_, header_line_, name, fmt::join(header_, ",")));
}

std::string CsvTable::where(std::size_t row, std::size_t col) const {
  return fmt::format("{}:{}:{}", source_, lines_[row], cell_columns_[row][col]);
}

std::string CsvTable::where_header(std::size_t col) const {
  return fmt::format("{}:{}:{}", source_, header_line_, header_columns_[col]);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  double value = 0.0;
  const auto* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, value);
  if (s.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(fmt::format("{}: column '{}' has '{}'; allowed: a finite decimal number", where(row, col),
                                 header_[col], s));
  }
  return value;
}

std::vector<double> CsvTable::numeric_column(std::size_t col) const {
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < rows(); ++r) out[r] = number(r, col);
  return out;
}

std::string format_csv_number(double value) { return fmt::format("{}", value); }

}  // namespace rampart::data
