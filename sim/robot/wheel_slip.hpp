#pragma once
// The longitudinal slip ratio of a wheel: (omega r - v_contact) / max(|omega r|,
// |v_contact|, eps). 0 when rolling, +1 spinning on the spot, -1 locked and sliding.

#include <algorithm>
#include <cmath>

namespace protean::sim {

inline constexpr double kSlipEpsilonMps = 0.01;  ///< the denominator's floor (m/s)

/// `rim_speed_mps` is omega r; `contact_speed_mps` the wheel centre's speed along the
/// wheel's rolling direction.
inline double longitudinal_slip_ratio(double rim_speed_mps, double contact_speed_mps) {
  const double scale = std::max({std::abs(rim_speed_mps), std::abs(contact_speed_mps), kSlipEpsilonMps});
  return (rim_speed_mps - contact_speed_mps) / scale;
}

}  // namespace protean::sim
