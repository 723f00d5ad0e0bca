#pragma once
// A chunk of contacts of one interaction group in structure-of-arrays form: the geometry and
// kinematics that the solver fills in, and the forces the laws write. Each law runs one tight
// loop over a whole batch (one virtual call per law per chunk, never per contact).
#include <cstddef>

namespace rampart::engine {

struct ContactBatch {
  static constexpr std::size_t capacity = 128;
  std::size_t n = 0;
  double dt = 0.0;
  bool wall = false;            // contacts with a wall: body j has infinite radius and mass

  // Geometry and kinematics (in). n points from body j to body i; vn > 0 when approaching.
  double nx[capacity], ny[capacity], nz[capacity];
  double delta[capacity];       // overlap, m
  double r_eff[capacity];       // R* = R_i R_j/(R_i + R_j) (wall: R_i), m
  double m_eff[capacity];       // m* (wall: m_i), kg
  double a_contact[capacity];   // √(R*·δ), the Hertzian contact radius, m (filled by the solver: Hertz and Mindlin share it)
  double ai[capacity], aj[capacity];  // centre-to-contact-point distances R − δ/2, m (wall: aj = 0)
  double vn[capacity];          // normal approach speed at the contact point, m/s
  double vtx[capacity], vty[capacity], vtz[capacity];  // tangential relative velocity of i, m/s
  double wrx[capacity], wry[capacity], wrz[capacity];  // ω_i − ω_j, rad/s
  double* history[capacity];    // this contact's history row (the law adds its own offset)

  // Forces (out). fn > 0 repels. ft and mr act on i; j gets the reaction.
  double fn[capacity];          // normal force, N
  double kn[capacity];          // normal stiffness k_n = dF/dδ at this overlap, N/m
  double kt[capacity];          // tangential stiffness the normal law gives the contact (LIGGGHTS cdata.kt), N/m
  double sn[capacity];          // stiffness the restitution damping is based on (S_n), N/m
  double gamma_n[capacity];     // normal damping coefficient, kg/s
  double ftx[capacity], fty[capacity], ftz[capacity];  // tangential force on i, N
  double mrx[capacity], mry[capacity], mrz[capacity];  // rolling-resistance torque on i, N·m
};

}  // namespace rampart::engine
