#include <rampart/data/recording.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <rampart/data/atomic_file.h>
#include <rampart/data/csv_table.h>
#include <rampart/design/signal.h>
#include <rampart/design/similitude.h>
#include <rampart/engine/error.h>
#include <nlohmann/json.hpp>

namespace rampart::data {

namespace {

// Times strictly increasing and evenly spaced to within half a sample: a gap is an error, since
// every feature assumes a continuous record.
double check_times(const CsvTable& t, std::size_t col, const std::vector<double>& ts) {
  if (ts.size() < 2) throw InputError(fmt::format("{}: fewer than 2 rows; allowed: a time series", t.source()));
  std::vector<double> d;
  for (std::size_t i = 1; i < ts.size(); ++i) {
    if (!(ts[i] > ts[i - 1])) {
      throw InputError(fmt::format("{}: t_s {} after {}: time must increase strictly", t.where(i, col), ts[i], ts[i - 1]));
    }
    d.push_back(ts[i] - ts[i - 1]);
  }
  const double median = design::median(d);
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 1.5 * median) {
      throw InputError(fmt::format("{}: a gap of {:.6g} s before t_s {} (the record is sampled every {:.6g} s); allowed: a "
                                   "continuous record",
                                   t.where(i + 1, col), d[i], ts[i + 1], median));
    }
  }
  return median;
}

// The first sample after the gate's opening (a sample at t stands for the interval that ends at
// t, so one at the opening itself is still before the flow): it must be the first interval's.
std::size_t opening_sample(const CsvTable& t, std::size_t col, const std::vector<double>& ts, double interval_s, double gate_time_s) {
  std::size_t first = 0;
  while (first < ts.size() && ts[first] - gate_time_s < 0.5 * interval_s) ++first;
  if (ts.size() - first < 2) {
    throw InputError(fmt::format("{}: fewer than 2 rows after the gate's opening at t_s = {} s (--gate-time; the record ends at {} s); "
                                 "allowed: a gate time inside the record",
                                 t.source(), gate_time_s, ts.back()));
  }
  const double start = ts[first] - gate_time_s;
  if (start > 1.5 * interval_s) {
    throw InputError(fmt::format("{}: t_s {}: the record starts {:.6g} s after the gate's opening (at t_s = {} s), {:.3g} samples late; "
                                 "allowed: a record from the opening on (its first sample at most one interval, {:.6g} s, after it): "
                                 "if the gate opened later in the record's clock, give that time with --gate-time",
                                 t.where(first, col), ts[first], start, gate_time_s, start / interval_s - 1.0, interval_s));
  }
  return first;
}

// The time column, t_s: a record timed in another unit (t_ms, a logger's default) is named as such.
std::size_t time_column(const CsvTable& t) {
  if (const auto c = t.find_column("t_s")) return *c;
  for (std::size_t c = 0; c < t.header().size(); ++c) {
    const std::string& h = t.header()[c];
    if (h.rfind("t_", 0) == 0 || h == "t" || h == "time") {
      throw InputError(fmt::format("{}: column '{}': time must be in seconds; allowed: t_s (convert the record first)", t.where_header(c), h));
    }
  }
  return t.column("t_s");  // names the missing column and the header
}

}  // namespace

Recording read_recording(const RecordingFiles& files, int expected_cells, double probe_length_m) {
  Recording rec;
  rec.files = files;
  const auto t = CsvTable::read(files.force_csv);
  const std::size_t tc = time_column(t);
  // Every column names its quantity with a unit suffix (design/similitude.h); force columns are N.
  std::vector<std::pair<int, std::size_t>> cells;
  std::optional<std::size_t> total;
  for (std::size_t c = 0; c < t.header().size(); ++c) {
    const std::string& h = t.header()[c];
    if (c == tc) continue;
    if (h.size() > 3 && h.substr(h.size() - 3) == "_kN") {
      throw InputError(fmt::format("{}: column '{}': forces must be in N; allowed: {}N (the values times 1000)", t.where_header(c), h,
                                   h.substr(0, h.size() - 2)));
    }
    if (!design::scaling_for_column(h)) {
      // Any other unit reads as "no unit" to the suffix table (SI base units only).
      throw InputError(fmt::format("{}: column '{}' carries no unit suffix Rampart reads; allowed: t_s, F_total_N, F_cell<k>_N "
                                   "(forces in N, time in s: convert the record first)",
                                   t.where_header(c), h));
    }
    if (h == "F_total_N") {
      total = c;
    } else if (h.rfind("F_cell", 0) == 0 && h.size() > 8 && h.substr(h.size() - 2) == "_N") {
      const std::string k = h.substr(6, h.size() - 8);
      if (k.empty() || !std::all_of(k.begin(), k.end(), ::isdigit)) {
        throw InputError(fmt::format("{}: column '{}': allowed: F_cell<k>_N with k = 1, 2, …", t.where_header(c), h));
      }
      cells.push_back({std::stoi(k), c});
    } else {
      throw InputError(fmt::format("{}: column '{}' is not a force record; allowed: t_s, F_total_N, F_cell<k>_N", t.where_header(c), h));
    }
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].first != static_cast<int>(i + 1)) {
      throw InputError(fmt::format("{}: cell columns F_cell1_N … must be numbered from 1 without a gap; found F_cell{}_N",
                                   t.where_header(cells[i].second), cells[i].first));
    }
  }
  if (!total && cells.empty()) throw InputError(fmt::format("{}: no force column; allowed: F_total_N and/or F_cell<k>_N", t.source()));
  if (!cells.empty() && static_cast<int>(cells.size()) != expected_cells) {
    throw InputError(fmt::format("{}: {} load-cell columns, but the scenario's barrier has {} load cells", t.source(), cells.size(),
                                 expected_cells));
  }
  auto& f = rec.record.force;
  f.t_s = t.numeric_column(tc);
  rec.interval_s = check_times(t, tc, f.t_s);
  for (const auto& [k, c] : cells) f.cell_N.push_back(t.numeric_column(c));
  if (total) f.total_N = t.numeric_column(*total);
  // The diagnosis compares the record sample by sample with runs whose first sample is the mean
  // over the first interval after the gate opened, so the record must start there too.
  const std::size_t first = opening_sample(t, tc, f.t_s, rec.interval_s, files.gate_time_s);
  const auto from_first = [&](std::vector<double>& v) {
    v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(first));
  };
  for (double& ti : f.t_s) ti -= files.gate_time_s;
  from_first(f.t_s);
  for (auto& cn : f.cell_N) from_first(cn);
  if (total) {
    from_first(f.total_N);
  } else {
    f.total_N.assign(f.t_s.size(), 0.0);
    for (const auto& cn : f.cell_N) {
      for (std::size_t i = 0; i < cn.size(); ++i) f.total_N[i] += cn[i];
    }
  }
  // The load on a rigid barrier pushes it downstream (Rampart's + sign, as the runs'): a record
  // whose load is mostly negative was logged with the other sign convention, and would be
  // compared with the runs as no load at all.
  {
    const auto [least, most] = std::minmax_element(f.total_N.begin(), f.total_N.end());
    const double least_N = f.total_N.empty() ? 0.0 : *least, most_N = f.total_N.empty() ? 0.0 : *most;
    if (least_N < 0.0 && most_N < 0.5 * -least_N) {
      throw InputError(fmt::format("{}: the load is negative (down to {:.4g} N, up to only {:.4g} N); allowed: the force on the barrier "
                                   "positive, downstream + (negate the record's force columns)",
                                   t.source(), least_N, most_N));
    }
  }
  if (f.cell_N.empty()) f.cell_N.push_back(f.total_N);
  rec.has_cells = !cells.empty();
  rec.has_total = total.has_value();
  f.cell_height_m.assign(f.cell_N.size(), 0.0);

  if (files.probe_csv) {
    const auto p = CsvTable::read(*files.probe_csv);
    design::ProbeRecord pr;
    pr.name = "recording";
    pr.length_m = probe_length_m;
    const std::size_t pt = time_column(p);
    pr.t_s = p.numeric_column(pt);
    if (pr.t_s.size() >= 2) check_times(p, pt, pr.t_s);
    pr.v_mps = p.numeric_column(p.column("v_mean_mps"));
    pr.h_flow_m = p.numeric_column(p.column("h_flow_m"));
    if (auto n = p.find_column("n_particles")) {
      pr.n_particles = p.numeric_column(*n);
    } else {
      // Without counts every sample with a flow height is read.
      for (double h : pr.h_flow_m) pr.n_particles.push_back(h > 0.0 ? 1e9 : 0.0);
    }
    pr.mass_kg.assign(pr.t_s.size(), 0.0);  // unknown: the probe's α is not computed from a recording
    // The same clock as the force record: t = 0 at the gate's opening, nothing before it.
    std::size_t before = 0;
    while (before < pr.t_s.size() && pr.t_s[before] - files.gate_time_s < -1e-9) ++before;
    if (pr.t_s.size() - before < 2) {
      throw InputError(fmt::format("{}: fewer than 2 rows at or after the gate's opening (--gate-time {} s); allowed: a probe record "
                                   "that covers the flow",
                                   p.source(), files.gate_time_s));
    }
    for (auto* v : {&pr.t_s, &pr.v_mps, &pr.h_flow_m, &pr.n_particles, &pr.mass_kg}) {
      v->erase(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(before));
    }
    for (double& ti : pr.t_s) ti = std::max(0.0, ti - files.gate_time_s);
    rec.record.probes.push_back(std::move(pr));
  }
  if (files.observed_json) {
    const auto text = read_file(*files.observed_json, "the observed deposit (a JSON object)");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("{}: not JSON: {}", files.observed_json->string(), e.what()));
    }
    if (!j.is_object()) throw InputError(fmt::format("{}: must be a JSON object", files.observed_json->string()));
    for (auto it = j.begin(); it != j.end(); ++it) {
      // The key is named before its value is judged.
      const std::string& key = it.key();
      constexpr std::array<std::string_view, 4> keys{"deposit_height_m", "retained_mass_kg", "deposit_height_sd_m", "retained_mass_sd_kg"};
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        throw InputError(fmt::format("{}: {}: unknown key; allowed: {}", files.observed_json->string(), key, fmt::join(keys, ", ")));
      }
      if (!it.value().is_number() || !std::isfinite(it.value().get<double>())) {
        throw InputError(fmt::format("{}: {} {}: must be a finite number", files.observed_json->string(), key, it.value().dump()));
      }
      const double v = it.value().get<double>();
      if (v < 0.0) {
        throw InputError(fmt::format("{}: {} {}: must be >= 0 ({})", files.observed_json->string(), key, v,
                                     key.find("_sd_") != std::string::npos ? "a measurement s.d." : "a height or a mass"));
      }
      if (key == "deposit_height_m") rec.record.h_deposit_m = v;
      if (key == "retained_mass_kg") rec.record.m_retained_kg = v;
      if (key == "deposit_height_sd_m") rec.h_deposit_sd_m = v;
      if (key == "retained_mass_sd_kg") rec.m_retained_sd_kg = v;
    }
  }
  return rec;
}

}  // namespace rampart::data
