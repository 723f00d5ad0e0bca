// Constant directional torque rolling resistance (LIGGGHTS 3.8 rolling_friction cdt; Ai et al.
// 2011, Powder Technol. 206, model A): M_r = −μ_r·R*·k_n·δ·ω_t/|ω| with ω = ω_i − ω_j and ω_t
// its part normal to n (twisting is not resisted). As LIGGGHTS 3.8 — its source
// (rolling_model_cdt.h) and its Debian binary (a sphere 50 µm into a plane, approaching at
// 0.5 m/s and spun about the tangent and the normal) — the torque is built on the elastic force
// k_n·δ, without the damping (or cohesion), and scaled by the whole relative spin, so a contact
// that also twists resists rolling less.
#include <cmath>

#include "laws.h"

namespace rampart::engine::laws {

namespace {

class Cdt final : public ContactLaw {
 public:
  explicit Cdt(double mu_r) : mu_r_(mu_r) {}
  void apply(ContactBatch& b) const override {
    for (std::size_t k = 0; k < b.n; ++k) {
      const double wn = b.wrx[k] * b.nx[k] + b.wry[k] * b.ny[k] + b.wrz[k] * b.nz[k];
      const double tx = b.wrx[k] - wn * b.nx[k], ty = b.wry[k] - wn * b.ny[k], tz = b.wrz[k] - wn * b.nz[k];
      const double mag = std::sqrt(b.wrx[k] * b.wrx[k] + b.wry[k] * b.wry[k] + b.wrz[k] * b.wrz[k]);
      const double c = mag > 0.0 ? -mu_r_ * b.r_eff[k] * b.kn[k] * b.delta[k] / mag : 0.0;
      b.mrx[k] = c * tx;
      b.mry[k] = c * ty;
      b.mrz[k] = c * tz;
    }
  }

 private:
  double mu_r_;
};

}  // namespace

LawEntry rolling_cdt() {
  return {LawKind::rolling,
          "cdt",
          "constant directional torque M = mu_r R* k_n delta (LIGGGHTS 3.8 rolling_friction cdt)",
          {{"rolling_friction", "-", "rolling resistance coefficient mu_r", 0.0, INFINITY, true, true, std::nullopt}},
          [](const ParamValues& p, const LawContext&) -> std::unique_ptr<ContactLaw> {
            return std::make_unique<Cdt>(p.at("rolling_friction"));
          }};
}

}  // namespace rampart::engine::laws
