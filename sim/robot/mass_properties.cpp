#include "sim/robot/mass_properties.hpp"

#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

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

std::pair<Eigen::Matrix3d, Eigen::Vector3d> principal_axes(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  const Eigen::Matrix3d V = eigen.eigenvectors();
  Eigen::Matrix3d R;
  std::array<bool, 3> used{false, false, false};
  for (int k = 0; k < 3; ++k) {
    int best = -1;
    for (int j = 0; j < 3; ++j) {
      if (!used[j] && (best < 0 || std::abs(V(k, j)) > std::abs(V(k, best)))) best = j;
    }
    used[best] = true;
    R.col(k) = V(k, best) >= 0 ? V.col(best) : Eigen::Vector3d(-V.col(best));
  }
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  const Eigen::Matrix3d D = R.transpose() * inertia * R;
  return {R, D.diagonal()};
}

PrincipalFrame principal_frame(const Eigen::Isometry3d& X_FI, const Eigen::Matrix3d& inertia_I) {
  const auto [R, diagonal] = principal_axes(inertia_I);
  PrincipalFrame frame;
  frame.X_FB = X_FI;
  frame.X_FB.linear() = X_FI.linear() * R;
  frame.inertia_diagonal = diagonal;
  return frame;
}

}  // namespace protean::sim
