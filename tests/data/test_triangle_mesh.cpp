#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <rampart/data/triangle_mesh.h>
#include <rampart/engine/error.h>
#include <rampart/engine/simulation.h>

using namespace rampart;
using namespace rampart::engine;

namespace {

const std::string barrier_stl = std::string(RAMPART_SOURCE_DIR) + "/data/peer/liggghts-barrier.stl";

ContactModelSpec laws() {
  ContactModelSpec m;
  m.damping = {"restitution", {{"restitution", 0.5}}};
  m.tangential = {"mindlin", {{"friction", 0.3}}};
  return m;
}

// The flume-A barrier (SCENARIO.md §2, §6) as a rectangle of four load cells.
WallSpec barrier_rectangle() {
  WallSpec rect;
  rect.name = "barrier";
  rect.shape = WallShape::rectangle;
  rect.point = {1.30, 0, 0};
  rect.edge_u = {0, 0.08, 0};
  rect.edge_v = {0, 0, 0.20};
  rect.load_cells = 4;
  rect.laws = laws();
  return rect;
}

// A sphere thrown obliquely at the flume-A barrier, modelled as `barrier`.
std::pair<Vec3, double> throw_at(const WallSpec& barrier) {
  SimulationSpec s;
  s.gravity_mps2 = {0, 0, 0};
  s.material = {2500.0, 5e6, 0.3};
  s.particle_laws = laws();
  s.positions = {{1.30 - 0.0026, 0.04, 0.12}};
  s.radii = {0.0025};
  s.velocities = {{1.0, 0.3, -0.2}};
  s.walls = {barrier};
  s.time_step_s = 1e-6;
  s.threads = 1;
  auto sim = Simulation::create(s);
  sim.advance_to(0.004);
  double peak = 0;
  for (const auto& w : sim.wall_samples(sim.wall("barrier"))) peak = std::max(peak, w.cell_force[2].x);
  const auto& p = sim.particles();
  return {{p.vx[0], p.vy[0], p.vz[0]}, peak};
}

}  // namespace

TEST_CASE("the LIGGGHTS barrier mesh reads as two triangles and acts as the same rectangle") {
  const auto triangles = data::read_triangle_mesh(barrier_stl);
  REQUIRE(triangles.size() == 2);
  const WallSpec rect = barrier_rectangle();
  WallSpec mesh = rect;
  mesh.shape = WallShape::mesh;
  mesh.triangles = triangles;
  const auto [v_rect, f_rect] = throw_at(rect);
  const auto [v_mesh, f_mesh] = throw_at(mesh);
  CHECK(v_rect.x < 0.0);  // it rebounded
  CHECK(v_mesh.x == doctest::Approx(v_rect.x).epsilon(1e-9));
  CHECK(v_mesh.y == doctest::Approx(v_rect.y).epsilon(1e-9));
  CHECK(v_mesh.z == doctest::Approx(v_rect.z).epsilon(1e-9));
  CHECK(f_mesh == doctest::Approx(f_rect).epsilon(1e-9));  // z = 0.12 m: load cell 3
  CHECK(f_rect > 0.0);
}

TEST_CASE("a barrier of 1280 triangles (binned) acts as the same rectangle") {
  // 16 x 40 squares of 5 mm, two triangles each: the throw of the test above lands on a vertex
  // that six triangles share, so the nearest-triangle choice meets ties.
  const WallSpec rect = barrier_rectangle();
  WallSpec mesh = rect;
  mesh.shape = WallShape::mesh;
  const double h = 0.005;
  for (int iy = 0; iy < 16; ++iy) {
    for (int iz = 0; iz < 40; ++iz) {
      const Vec3 a{1.30, iy * h, iz * h}, b{1.30, (iy + 1) * h, iz * h}, c{1.30, (iy + 1) * h, (iz + 1) * h}, d{1.30, iy * h, (iz + 1) * h};
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }
  const auto [v_rect, f_rect] = throw_at(rect);
  const auto [v_mesh, f_mesh] = throw_at(mesh);
  CHECK(v_rect.x < 0.0);
  CHECK(v_mesh.x == doctest::Approx(v_rect.x).epsilon(1e-9));
  CHECK(v_mesh.y == doctest::Approx(v_rect.y).epsilon(1e-9));
  CHECK(v_mesh.z == doctest::Approx(v_rect.z).epsilon(1e-9));
  CHECK(f_mesh == doctest::Approx(f_rect).epsilon(1e-9));
}

TEST_CASE("mesh files that cannot be used are refused by name") {
  const auto message = [](const std::filesystem::path& path) -> std::string {
    try {
      data::read_triangle_mesh(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  CHECK(message("barrier.step").find("barrier.step: mesh format '.step' is not read; allowed: .stl, .off, .obj, .ply") !=
        std::string::npos);
  CHECK_THROWS_AS(data::read_triangle_mesh("/no/such/barrier.stl"), IoError);
  CHECK(message("/no/such/barrier.stl").find("/no/such/barrier.stl: cannot open") != std::string::npos);
  const auto bad = std::filesystem::temp_directory_path() / "rampart-bad-mesh.off";
  std::ofstream(bad) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  CHECK_THROWS_AS(data::read_triangle_mesh(bad), InputError);
  CHECK(message(bad).find("rampart-bad-mesh.off") != std::string::npos);
  std::filesystem::remove(bad);
  WallSpec empty;
  empty.name = "m";
  empty.shape = WallShape::mesh;
  empty.laws = laws();
  SimulationSpec s;
  s.particle_laws = laws();
  s.walls = {empty};
  try {
    Simulation::create(s);
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("wall 'm': a mesh wall has no triangles") != std::string::npos);
  }
}
