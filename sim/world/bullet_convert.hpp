#pragma once
// Conversions between Eigen (the rest of protean) and Bullet's vector and transform types.

#include <LinearMath/btTransform.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace protean::sim {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btQuaternion to_bt_quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

inline btTransform to_bt(const Eigen::Isometry3d& X) {
  return btTransform(to_bt_quaternion(X.linear()), to_bt(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d from_bt(const btTransform& X) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  const btQuaternion q = X.getRotation();
  result.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  result.translation() = from_bt(X.getOrigin());
  return result;
}

}  // namespace protean::sim
