// Elastic–plastic spring rolling resistance (LIGGGHTS 3.8 rolling_friction epsd2; Iwashita & Oda
// 1998; Ai et al. 2011 model C without the dashpot): each step M += −k_r·ω_t·dt, kept in the
// tangent plane, limited to |M| ≤ μ_r·R*·|F_n|, with k_r = k_t·R*² on the contact's tangential
// stiffness (8·G*·√(R*δ) for Hertz). That is LIGGGHTS 3.8's spring, in its source
// (rolling_model_epsd2.h) and measured on its Debian binary (a sphere spun on a plane:
// k_r = 0.0100 N·m/rad at δ = 50 µm, d = 5 mm, E = 5 MPa); the 2.25·k_n·μ_r²·R*² of Ai et al.
// belongs to its epsd model and is 14 times softer there at μ_r = 0.2.
#include <cmath>

#include "laws.h"

namespace rampart::engine::laws {

namespace {

class Epsd2 final : public ContactLaw {
 public:
  explicit Epsd2(double mu_r) : mu_r_(mu_r) {}
  int history_size() const override { return 3; }
  void apply(ContactBatch& b) const override {
    for (std::size_t k = 0; k < b.n; ++k) {
      double* m = b.history[k] + history_offset;
      const double nx = b.nx[k], ny = b.ny[k], nz = b.nz[k];
      const double wn = b.wrx[k] * nx + b.wry[k] * ny + b.wrz[k] * nz;
      const double kr = b.kt[k] * b.r_eff[k] * b.r_eff[k];
      double mx = m[0] - kr * (b.wrx[k] - wn * nx) * b.dt;
      double my = m[1] - kr * (b.wry[k] - wn * ny) * b.dt;
      double mz = m[2] - kr * (b.wrz[k] - wn * nz) * b.dt;
      const double mn = mx * nx + my * ny + mz * nz;
      mx -= mn * nx;
      my -= mn * ny;
      mz -= mn * nz;
      const double mag = std::sqrt(mx * mx + my * my + mz * mz);
      const double limit = mu_r_ * b.r_eff[k] * std::abs(b.fn[k]);
      if (mag > limit) {
        const double s = limit / mag;
        mx *= s;
        my *= s;
        mz *= s;
      }
      m[0] = b.mrx[k] = mx;
      m[1] = b.mry[k] = my;
      m[2] = b.mrz[k] = mz;
    }
  }

 private:
  double mu_r_;
};

}  // namespace

LawEntry rolling_epsd2() {
  return {LawKind::rolling,
          "epsd2",
          "elastic-plastic rolling spring k_r = k_t R*^2, limit mu_r R* |F_n| (LIGGGHTS 3.8 epsd2)",
          {{"rolling_friction", "-", "rolling resistance coefficient mu_r", 0.0, INFINITY, true, true, std::nullopt}},
          [](const ParamValues& p, const LawContext&) -> std::unique_ptr<ContactLaw> {
            return std::make_unique<Epsd2>(p.at("rolling_friction"));
          }};
}

}  // namespace rampart::engine::laws
