#include <rampart/data/liggghts_dump.h>

#include <charconv>
#include <sstream>

#include <fmt/format.h>
#include <rampart/data/atomic_file.h>
#include <rampart/engine/error.h>

namespace rampart::data {

ParticleDump parse_liggghts_dump(std::string_view text, const std::string& source) {
  std::vector<std::string_view> lines;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto eol = text.find('\n', pos);
    lines.push_back(text.substr(pos, (eol == std::string_view::npos ? text.size() : eol) - pos));
    pos = eol == std::string_view::npos ? text.size() : eol + 1;
  }
  std::size_t atoms_line = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].starts_with("ITEM: ATOMS")) {
      atoms_line = k;
      break;
    }
  }
  if (atoms_line == 0) throw InputError(fmt::format("{}: no 'ITEM: ATOMS' line; not a LIGGGHTS text dump", source));
  std::vector<std::string> cols;
  {
    std::istringstream in{std::string(lines[atoms_line].substr(11))};
    for (std::string c; in >> c;) cols.push_back(c);
  }
  const char* needed[] = {"id", "x", "y", "z", "vx", "vy", "vz", "radius", "mass"};
  int at[9];
  for (int q = 0; q < 9; ++q) {
    at[q] = -1;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (cols[c] == needed[q]) at[q] = static_cast<int>(c);
    }
    if (at[q] < 0) {
      throw InputError(fmt::format("{}:{}: the ATOMS header has no column '{}'; needed: id x y z vx vy vz radius mass",
                                   source, atoms_line + 1, needed[q]));
    }
  }
  ParticleDump d;
  for (std::size_t k = atoms_line + 1; k < lines.size(); ++k) {
    std::string_view line = lines[k];
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    std::vector<double> v;
    std::size_t col = 1;
    while (!line.empty()) {
      const auto s = line.find_first_not_of(" \t\r");
      if (s == std::string_view::npos) break;
      col += s;
      line.remove_prefix(s);
      const auto e = std::min(line.find_first_of(" \t\r"), line.size());
      double x = 0;
      const auto [ptr, ec] = std::from_chars(line.data(), line.data() + e, x);
      if (ec != std::errc() || ptr != line.data() + e) {
        throw InputError(fmt::format("{}:{}:{}: '{}' is not a number", source, k + 1, col, line.substr(0, e)));
      }
      v.push_back(x);
      col += e;
      line.remove_prefix(e);
    }
    if (v.size() < cols.size()) {
      throw InputError(fmt::format("{}:{}: {} values for {} columns", source, k + 1, v.size(), cols.size()));
    }
    d.ids.push_back(static_cast<long>(v[at[0]]));
    d.positions.push_back({v[at[1]], v[at[2]], v[at[3]]});
    d.velocities.push_back({v[at[4]], v[at[5]], v[at[6]]});
    d.radii.push_back(v[at[7]]);
    d.masses.push_back(v[at[8]]);
  }
  return d;
}

ParticleDump read_liggghts_dump(const std::filesystem::path& path) {
  return parse_liggghts_dump(read_file(path, "this LIGGGHTS dump"), path.string());
}

}  // namespace rampart::data
