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
// While it looks for the cycle it keeps each update's gain and an 8-byte hash of P
// (about 100 bytes an update for N = 6), for at most kMaxLooked updates; a hash that
// matches is confirmed by recomputing that P from the start, so a collision is never
// taken for a cycle. With no cycle by then it computes every gain, keeping nothing.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace protean::sim::metrics {

template <int N>
class GainSchedule {
 public:
  using Covariance = Eigen::Matrix<double, N, N>;
  using Gain = Eigen::Matrix<double, N, 2>;
  static constexpr std::size_t kMaxLooked = 8192;

  GainSchedule(const Covariance& F, const Covariance& Q, double r) : F_(F), Q_(Q), r_(r) {}

  /// Starts the recursion from the covariance after the filter's initialisation.
  void start(const Covariance& P0) {
    P0_ = P0;
    P_ = P0;
    gains_.clear();
    hashes_.clear();
    cycle_from_ = cycle_length_ = 0;
    looking_ = true;
    n_ = 0;
  }

  /// The gain of the next update (its prediction and measurement update of P are taken).
  Gain next() {
    const std::size_t n = n_++;
    if (cycle_length_ > 0) return gains_[cycle_from_ + (n - cycle_from_) % cycle_length_];
    const Gain K = step(P_);
    if (!looking_) return K;
    gains_.push_back(K);
    const std::uint64_t h = hash(P_);
    if (const auto it = hashes_.find(h); it != hashes_.end() && same_as_after(it->second, P_)) {
      // P after update n equals P after update m: update n + 1 is update m + 1's again.
      cycle_from_ = it->second + 1;
      cycle_length_ = n - it->second;
      hashes_ = {};
      return K;
    }
    hashes_.emplace(h, n);
    if (gains_.size() >= kMaxLooked) {
      looking_ = false;
      gains_ = {};
      hashes_ = {};
    }
    return K;
  }

  /// Updates taken so far; the cycle's start and length once found (0 before).
  std::size_t updates() const { return n_; }
  std::size_t cycle_length() const { return cycle_length_; }

 private:
  /// One update of P; its gain.
  Gain step(Covariance& P) const {
    P = F_ * P * F_.transpose() + Q_;
    const Eigen::Matrix2d S = P.template topLeftCorner<2, 2>() + r_ * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d S_inv = S.inverse();
    const Gain K = P.template leftCols<2>() * S_inv;
    P -= K * S * K.transpose();
    P = 0.5 * (P + P.transpose()).eval();
    return K;
  }

  static std::uint64_t hash(const Covariance& P) {
    // FNV-1a over the matrix's bytes.
    unsigned char bytes[sizeof(double) * N * N];
    std::memcpy(bytes, P.data(), sizeof(bytes));
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char b : bytes) h = (h ^ b) * 0x100000001b3ULL;
    return h;
  }

  /// Whether P after update m (recomputed from the start) is P, bit for bit.
  bool same_as_after(std::size_t m, const Covariance& P) const {
    Covariance Pm = P0_;
    for (std::size_t i = 0; i <= m; ++i) step(Pm);
    return std::memcmp(Pm.data(), P.data(), sizeof(double) * N * N) == 0;
  }

  Covariance F_, Q_;
  double r_;
  Covariance P0_ = Covariance::Zero();
  Covariance P_ = Covariance::Zero();
  std::vector<Gain> gains_;                                ///< update i's gain, while looking and once cycling
  std::unordered_map<std::uint64_t, std::size_t> hashes_;  ///< hash of P after update i -> i
  std::size_t cycle_from_ = 0, cycle_length_ = 0;
  bool looking_ = true;
  std::size_t n_ = 0;
};

}  // namespace protean::sim::metrics
