#pragma once
// Drag coefficient of a smooth sphere over the whole subcritical range,
// C_d = 24/Re·(1 + 0.15·Re^0.687) + 0.42/(1 + 42500·Re^−1.16) (Clift & Gauvin 1971, as given in
// Clift, Grace & Weber 1978). Used by the air_drag body force and by the similitude check.
#include <cmath>

namespace rampart::engine {

inline double sphere_drag_coefficient(double reynolds) {
  return 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687)) + 0.42 / (1.0 + 42500.0 * std::pow(reynolds, -1.16));
}

}  // namespace rampart::engine
