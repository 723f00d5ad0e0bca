#pragma once
// Registry entries of the built-in laws, one function per law file. registry.cpp lists them.
#include <cmath>

#include <rampart/engine/registry.h>

namespace rampart::engine::laws {

LawEntry normal_hertz();
LawEntry normal_linear();
LawEntry damping_restitution();
LawEntry damping_mass_restitution();
LawEntry damping_none();
LawEntry tangential_mindlin();
LawEntry tangential_linear();
LawEntry tangential_none();
LawEntry rolling_cdt();
LawEntry rolling_epsd2();
LawEntry cohesion_sjkr();

BodyForceEntry body_air_drag();
BodyForceEntry body_viscous_drag();
BodyForceEntry body_local_damping();

// β = ln e / √(ln²e + π²), the damping ratio of a linear oscillator that rebounds with e.
double restitution_beta(double e);

// γ_n = −2·f·β·√(S_n·m*) (LIGGGHTS model hertz / hooke; see damping_restitution.cpp).
inline double restitution_gamma(double beta, double factor, double sn, double m_eff) {
  return -2.0 * factor * beta * std::sqrt(sn * m_eff);
}

}  // namespace rampart::engine::laws
