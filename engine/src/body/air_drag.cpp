// Air drag on each sphere in still air: F = −½·ρ_a·C_d(Re)·π·r²·|v|·v, Re = ρ_a·|v|·2r/μ_a,
// C_d(Re) of a smooth sphere (drag.h). The grain-Reynolds scale effect of lab slides (Kesseler et al. 2020) is
// this force; `scale` multiplies it (a fitted correction, 1 for a smooth sphere).
#include <cmath>
#include <numbers>

#include <rampart/engine/drag.h>

#include "../contact/laws.h"

namespace rampart::engine::laws {

namespace {

class AirDrag final : public BodyForceLaw {
 public:
  AirDrag(double rho, double mu, double scale) : rho_(rho), mu_(mu), scale_(scale) {}
  Stage stage() const override { return Stage::additive; }
  void apply(ParticleArrays& p, std::size_t begin, std::size_t end) const override {
    for (std::size_t i = begin; i < end; ++i) {
      const double v = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
      if (v == 0.0) continue;
      const double re = rho_ * v * 2.0 * p.r[i] / mu_;
      const double cd = sphere_drag_coefficient(re);
      const double c = -0.5 * scale_ * rho_ * cd * std::numbers::pi * p.r[i] * p.r[i] * v;
      p.fx[i] += c * p.vx[i];
      p.fy[i] += c * p.vy[i];
      p.fz[i] += c * p.vz[i];
    }
  }

 private:
  double rho_, mu_, scale_;
};

}  // namespace

BodyForceEntry body_air_drag() {
  return {"air_drag",
          "drag of still air on each sphere, C_d(Re) of Clift & Gauvin 1971",
          {{"air_density", "kg/m^3", "density of the air", 0.0, INFINITY, false, true, 1.2},
           {"air_viscosity", "Pa*s", "dynamic viscosity of the air", 0.0, INFINITY, false, true, 1.81e-5},
           {"scale", "-", "multiplier on the drag force", 0.0, INFINITY, true, true, 1.0}},
          [](const ParamValues& p) -> std::unique_ptr<BodyForceLaw> {
            return std::make_unique<AirDrag>(p.at("air_density"), p.at("air_viscosity"), p.at("scale"));
          }};
}

}  // namespace rampart::engine::laws
