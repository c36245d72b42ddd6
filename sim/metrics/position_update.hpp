#pragma once
// A Kalman filter's measurement update of its covariance when it measures the position,
// the state's first two coordinates, with variance r on each axis: the innovation
// covariance S = P_xy + r I, the gain K = P[:, xy] S^-1 and P - K S K', kept symmetric.
// The filters of tracking_filter.hpp take it on each update; gain_schedule.hpp takes it
// while it looks for the cycle of a linear filter's covariance.

#include <Eigen/Core>
#include <Eigen/LU>

namespace protean::sim::metrics {

/// Updates P in place; its gain, and S and S^-1 into `S` and `S_inv`.
template <int N>
Eigen::Matrix<double, N, 2> update_position_covariance(Eigen::Matrix<double, N, N>& P, double r, Eigen::Matrix2d& S,
                                                       Eigen::Matrix2d& S_inv) {
  S = P.template topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
  S_inv = S.inverse();
  const Eigen::Matrix<double, N, 2> K = P.template leftCols<2>() * S_inv;
  P -= K * S * K.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return K;
}

}  // namespace protean::sim::metrics
