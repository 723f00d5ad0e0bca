// Hertz normal force, as LIGGGHTS `model hertz` (SCENARIO.md §4; LIGGGHTS 3.8 documentation of
// pair gran): k_n = 4/3·Y*·√(R*δ), F = k_n·δ, and the damping stiffness S_n = 2·Y*·√(R*δ).
// It also gives the contact its tangential stiffness k_t = 8·G*·√(R*δ), as LIGGGHTS's hertz model
// hands S_t to the laws after it (the epsd2 rolling spring is built on it).
#include <cmath>

#include "laws.h"

namespace rampart::engine::laws {

namespace {

class Hertz final : public NormalLaw {
 public:
  Hertz(double youngs_eff, double shear_eff) : y_(youngs_eff), g8_(8.0 * shear_eff) {}
  void apply(ContactBatch& b) const override {
    for (std::size_t k = 0; k < b.n; ++k) {
      const double a = b.a_contact[k];
      b.kn[k] = (4.0 / 3.0) * y_ * a;
      b.sn[k] = 2.0 * y_ * a;
      b.kt[k] = g8_ * a;
      b.fn[k] = b.kn[k] * b.delta[k];
    }
  }
  double damping_factor() const override { return std::sqrt(5.0 / 6.0); }
  double contact_time(double m, double r, double v) const override {
    // Undamped Hertz impact duration, 2.868·(m*²/(R*·Y*²·v))^(1/5) (Johnson 1985, §11.4).
    return 2.868 * std::pow(m * m / (r * y_ * y_ * v), 0.2);
  }

 private:
  double y_;
  double g8_;
};

}  // namespace

LawEntry normal_hertz() {
  return {LawKind::normal,
          "hertz",
          "Hertz contact from the Young's moduli and Poisson ratios of the pair (LIGGGHTS model hertz)",
          {{"clip_attractive", "-", "1: clip the total normal force at 0 (LIGGGHTS limitForce on)", 0, 1, true, true, 0.0}},
          [](const ParamValues& p, const LawContext& c) -> std::unique_ptr<ContactLaw> {
            auto law = std::make_unique<Hertz>(c.material.youngs_eff_Pa(), c.material.shear_eff_Pa());
            law->clip_attractive = p.at("clip_attractive") != 0.0;
            return law;
          }};
}

}  // namespace rampart::engine::laws
