// Mindlin tangential stiffness k_t = 8·G*·√(R*δ) (LIGGGHTS model hertz, tangential history;
// SCENARIO.md §4: k_t = S_t), with the history spring and Coulomb limit of tangential_kernel.h.
#include <cmath>

#include "laws.h"
#include "tangential_kernel.h"

namespace rampart::engine::laws {

namespace {

class Mindlin final : public ContactLaw {
 public:
  Mindlin(double shear_eff, double mu) : g8_(8.0 * shear_eff), mu_(mu) {}
  int history_size() const override { return 3; }
  void apply(ContactBatch& b) const override {
    for (std::size_t k = 0; k < b.n; ++k) {
      tangential_history_step(b, k, g8_ * b.a_contact[k], mu_, history_offset);
    }
  }

 private:
  double g8_;
  double mu_;
};

}  // namespace

LawEntry tangential_mindlin() {
  return {LawKind::tangential,
          "mindlin",
          "Mindlin spring k_t = 8 G* sqrt(R* delta) with history and Coulomb limit (LIGGGHTS tangential history)",
          {{"friction", "-", "Coulomb friction coefficient mu", 0.0, INFINITY, true, true, std::nullopt}},
          [](const ParamValues& p, const LawContext& c) -> std::unique_ptr<ContactLaw> {
            return std::make_unique<Mindlin>(c.material.shear_eff_Pa(), p.at("friction"));
          }};
}

}  // namespace rampart::engine::laws
