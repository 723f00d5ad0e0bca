#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <rampart/data/recording.h>
#include <rampart/engine/error.h>

using namespace rampart;
namespace fs = std::filesystem;

namespace {

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST_CASE("a recording whose clock ran before the gate opened is read from the opening with --gate-time") {
  const auto dir = fs::temp_directory_path() / "rampart-recording-test";
  fs::remove_all(dir);
  // A logger started 3 ms before the opening (at t_s = 0.003); a probe on the same clock.
  const auto force = write(dir, "force.csv",
                           "t_s,F_total_N,F_cell1_N\n0.001,0.01,0.01\n0.002,-0.01,-0.01\n0.003,0.02,0.02\n0.004,1.0,1.0\n0.005,2.0,2.0\n0.006,3.0,3.0\n");
  const auto probe = write(dir, "probe.csv", "t_s,v_mean_mps,h_flow_m\n0.000,0,0\n0.002,0,0\n0.003,0.5,0.01\n0.005,1.0,0.02\n");
  data::RecordingFiles files{force, probe, {}};
  files.gate_time_s = 0.003;
  const auto rec = data::read_recording(files, 1, 0.1);
  REQUIRE(rec.record.force.t_s.size() == 3);  // the sample at the opening itself is before the flow
  CHECK(rec.record.force.t_s.front() == doctest::Approx(0.001));
  CHECK(rec.record.force.total_N.front() == 1.0);
  CHECK(rec.record.force.cell_N.at(0).back() == 3.0);
  REQUIRE(rec.record.probes.size() == 1);
  const auto& p = rec.record.probes[0];
  REQUIRE(p.t_s.size() == 2);
  CHECK(p.t_s.front() == doctest::Approx(0.0));
  CHECK(p.v_mps.front() == 0.5);
  CHECK(p.h_flow_m.back() == 0.02);

  // Read as it is (gate at 0), the same file starts at the first interval: accepted as it stands.
  CHECK(data::read_recording({force, {}, {}}, 1, 0.1).record.force.t_s.size() == 6);
  // A gate time past the record, or a record that starts later than one interval after it, is refused.
  files.probe_csv.reset();
  files.gate_time_s = 0.0055;
  CHECK_THROWS_WITH_AS(data::read_recording(files, 1, 0.1), doctest::Contains("fewer than 2 rows after the gate's opening"), InputError);
  const auto late = write(dir, "late.csv", "t_s,F_total_N\n0.010,0\n0.011,1\n0.012,2\n");
  CHECK_THROWS_WITH_AS(data::read_recording({late, {}, {}}, 1, 0.1),
                       doctest::Contains("late.csv:2:1: t_s 0.01: the record starts 0.01 s after the gate's opening"), InputError);
  fs::remove_all(dir);
}
