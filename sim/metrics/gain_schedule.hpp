#pragma once
// The gains of a linear Kalman filter that measures the position (the state's first two
// coordinates) with variance r on each axis. Its covariance recursion, the prediction
// P <- F P F' + Q and the measurement update P <- P - K S K' (kept symmetric), does not
// depend on the measurements. In floating point P therefore falls into a cycle: the same
// few matrices repeated bit for bit (a fixed point after about 20 updates for the
// constant-velocity sniper at 20 Hz, cycles of a few hundred after one to three thousand
// for the constant-acceleration ones). Once P repeats, the gains are the cycle's and are
// replayed, not computed: the same bits, without the covariance's matrix products.
//
// It looks for the cycle as Brent's algorithm does, comparing each P with one kept P, so
// looking costs a comparison an update and no memory. A cycle found, its gains are made
// once, by taking it once more. With no cycle by kMaxLooked updates it stops looking.

#include <cstddef>
#include <cstring>
#include <vector>

#include <Eigen/Core>

#include "sim/metrics/position_update.hpp"

namespace protean::sim::metrics {

template <int N>
class GainSchedule {
 public:
  using Covariance = Eigen::Matrix<double, N, N>;
  using Gain = Eigen::Matrix<double, N, 2>;
  static constexpr std::size_t kMaxLooked = 1 << 15;

  GainSchedule(const Covariance& F, const Covariance& Q, double r) : F_(F), Q_(Q), r_(r) {}

  /// Starts the recursion from the covariance after the filter's initialisation.
  void start(const Covariance& P0) {
    P_ = P0;
    kept_ = P0;
    cycle_.clear();
    power_ = lambda_ = 1;
    n_ = 0;
  }

  /// The gain of the next update (its prediction and measurement update of P are taken).
  Gain next() {
    const std::size_t n = n_++;
    if (!cycle_.empty()) return cycle_[(n - cycle_from_) % cycle_.size()];
    const Gain K = step(P_);
    if (n >= kMaxLooked) return K;
    if (std::memcmp(P_.data(), kept_.data(), sizeof(double) * N * N) == 0) {
      // P after this update is P of lambda_ updates ago: from here the recursion repeats
      // with that period. Its gains, from the next update on, are made once.
      Covariance P = P_;
      cycle_.reserve(lambda_);
      for (std::size_t i = 0; i < lambda_; ++i) cycle_.push_back(step(P));
      cycle_from_ = n + 1;
      return K;
    }
    if (power_ == lambda_) {
      kept_ = P_;
      power_ *= 2;
      lambda_ = 0;
    }
    ++lambda_;
    return K;
  }

  /// The cycle's length once found (0 before).
  std::size_t cycle_length() const { return cycle_.size(); }

 private:
  /// One update of P; its gain.
  Gain step(Covariance& P) const {
    P = F_ * P * F_.transpose() + Q_;
    Eigen::Matrix2d S, S_inv;
    return update_position_covariance(P, r_, S, S_inv);
  }

  Covariance F_, Q_;
  double r_;
  Covariance P_ = Covariance::Zero();
  Covariance kept_ = Covariance::Zero();  ///< Brent's tortoise: P at the last power of two
  std::size_t power_ = 1, lambda_ = 1;
  std::vector<Gain> cycle_;  ///< the cycle's gains, from update cycle_from_ on
  std::size_t cycle_from_ = 0;
  std::size_t n_ = 0;
};

}  // namespace protean::sim::metrics
