// Linear drag on each particle, F = −γ·v, with the same γ (force per velocity) on every particle:
// LIGGGHTS's and LAMMPS's `fix viscous` (F = − gamma · velocity; the torque is left alone). It
// stands for a drag in the Stokes regime and is what a LIGGGHTS deck reaches for to model air
// resistance or to drain energy; the quadratic `air_drag` is the drag of still air at the grain
// Reynolds numbers of a flow.
#include "../contact/laws.h"

namespace rampart::engine::laws {

namespace {

class ViscousDrag final : public BodyForceLaw {
 public:
  explicit ViscousDrag(double gamma) : gamma_(gamma) {}
  Stage stage() const override { return Stage::additive; }
  void apply(ParticleArrays& p, std::size_t begin, std::size_t end) const override {
    for (std::size_t i = begin; i < end; ++i) {
      p.fx[i] -= gamma_ * p.vx[i];
      p.fy[i] -= gamma_ * p.vy[i];
      p.fz[i] -= gamma_ * p.vz[i];
    }
  }

 private:
  double gamma_;
};

}  // namespace

BodyForceEntry body_viscous_drag() {
  return {"viscous_drag",
          "linear drag F = -gamma*v on each particle (LIGGGHTS/LAMMPS fix viscous)",
          {{"gamma", "kg/s", "damping coefficient, force per velocity, the same on every particle", 0.0, INFINITY, true, true,
            std::nullopt}},
          [](const ParamValues& p) -> std::unique_ptr<BodyForceLaw> { return std::make_unique<ViscousDrag>(p.at("gamma")); }};
}

}  // namespace rampart::engine::laws
