#pragma once
// The mass properties of a rigid body made of parts, all in one frame.

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace protean::sim {

struct MassPart {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m{0, 0, 0};
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about com_m (kg m^2)
};

/// The parts as one body: masses summed, the centre of mass their mass-weighted mean,
/// each inertia moved to it by the parallel-axis theorem and summed. `parts` must hold
/// a positive total mass.
MassPart combine_mass(const std::vector<MassPart>& parts);

/// Principal axes of an inertia tensor, ordered and signed to stay close to the input
/// frame (an already diagonal tensor gives the identity). Returns the rotation (its
/// columns the axes) and the diagonal.
std::pair<Eigen::Matrix3d, Eigen::Vector3d> principal_axes(const Eigen::Matrix3d& inertia);

/// A rigid body's frame as Bullet takes it: at its centre of mass, along its principal
/// axes, with the inertia diagonal there.
struct PrincipalFrame {
  Eigen::Isometry3d X_FB = Eigen::Isometry3d::Identity();  ///< in the frame F the inertial frame is given in
  Eigen::Vector3d inertia_diagonal{0, 0, 0};
};

/// The principal frame of a body whose inertial frame (origin at its centre of mass) is
/// X_FI and whose inertia about that centre is `inertia_I`, given in that frame.
PrincipalFrame principal_frame(const Eigen::Isometry3d& X_FI, const Eigen::Matrix3d& inertia_I);

}  // namespace protean::sim
