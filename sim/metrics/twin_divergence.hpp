#pragma once
// Twin runs whose cat-map seeds differ by epsilon: how long until their paths part. The
// cat map stretches an error by lambda = (3 + sqrt 5) / 2 = 2.618 per step along its
// unstable direction (Lyapunov exponent ln lambda = 0.962 per step), so an error epsilon
// in the seed reaches delta after about ln(delta / epsilon) / ln lambda FTOs: 2.39 FTOs
// more per decade of epsilon. Twins with epsilon = 0 must stay identical: allies
// recompute the path from the seed.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

inline constexpr double kCatMapStretch = 2.6180339887498949;  ///< (3 + sqrt 5) / 2

/// An FTO's drawn times, as ftos.csv records them.
struct DrawnFto {
  double t_s = 0.0;
  double t_a = 0.0;
  double placed_s = 0.0;
};

struct TwinDivergence {
  /// The first FTO (1-based) whose drawn times differ at all, and the first whose t_s or
  /// t_a differ by more than `tick_s`; empty while they agree.
  std::optional<std::int64_t> first_fto_differs, first_fto_diverged;
  /// The first sample time at which the twins are more than `separation_m` apart, and
  /// how many FTOs had appeared in the first twin by then.
  std::optional<double> separated_s;
  std::optional<std::int64_t> ftos_before_separation;
};

/// `positions_*` are the twins' positions at the same sample times `times_s` (the
/// shorter run bounds the comparison).
TwinDivergence twin_divergence(const std::vector<double>& times_s, const std::vector<Eigen::Vector2d>& positions_a,
                               const std::vector<Eigen::Vector2d>& positions_b, const std::vector<DrawnFto>& ftos_a,
                               const std::vector<DrawnFto>& ftos_b, double separation_m, double tick_s);

/// FTOs until an error `epsilon` in the seed's unit state grows past `delta` (both in
/// units of the state), at ln lambda per FTO: ln(delta / epsilon) / ln lambda.
double ftos_until_divergence(double epsilon, double delta);

}  // namespace protean::sim::metrics
