// Linear normal spring, F = k_n·δ, with a given stiffness (LIGGGHTS `model hooke/stiffness`;
// the linear spring–dashpot of Rocky in Geosciences 2022 and of PFC in seeds 000, 001). The
// tangential stiffness it gives the contact is k_t = k_n, as LIGGGHTS's hooke model.
#include <cmath>
#include <numbers>

#include "laws.h"

namespace rampart::engine::laws {

namespace {

class Linear final : public NormalLaw {
 public:
  explicit Linear(double k) : k_(k) {}
  void apply(ContactBatch& b) const override {
    for (std::size_t k = 0; k < b.n; ++k) {
      b.kn[k] = k_;
      b.sn[k] = k_;
      b.kt[k] = k_;
      b.fn[k] = k_ * b.delta[k];
    }
  }
  double damping_factor() const override { return 1.0; }
  double contact_time(double m, double, double) const override { return std::numbers::pi * std::sqrt(m / k_); }

 private:
  double k_;
};

}  // namespace

LawEntry normal_linear() {
  return {LawKind::normal,
          "linear",
          "linear spring F = k_n*delta (LIGGGHTS model hooke/stiffness, PFC linear contact)",
          {{"stiffness", "N/m", "normal spring stiffness k_n", 0.0, INFINITY, false, true, std::nullopt},
           {"clip_attractive", "-", "1: clip the total normal force at 0", 0, 1, true, true, 0.0}},
          [](const ParamValues& p, const LawContext&) -> std::unique_ptr<ContactLaw> {
            auto law = std::make_unique<Linear>(p.at("stiffness"));
            law->clip_attractive = p.at("clip_attractive") != 0.0;
            return law;
          }};
}

}  // namespace rampart::engine::laws
