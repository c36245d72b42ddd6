#include "sim/robot/mass_properties.hpp"

namespace protean::sim {

MassPart combine_mass(const std::vector<MassPart>& parts) {
  MassPart whole;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& p : parts) {
    whole.mass_kg += p.mass_kg;
    moment += p.mass_kg * p.com_m;
  }
  whole.com_m = moment / whole.mass_kg;
  for (const auto& p : parts) {
    const Eigen::Vector3d r = p.com_m - whole.com_m;
    whole.inertia += p.inertia + p.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return whole;
}

}  // namespace protean::sim
