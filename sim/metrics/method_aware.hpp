#pragma once
// The adversary who knows the method but not the seed. The paper's source is public: the
// cat map is linear mod 1 and eq. 5 is affine, so each FTO seen gives the map's state,
// and the map gives the next FTO. This adversary:
// 1. sees FTOs as dodges of the trajectory (dodge_detector.hpp), or, as an upper bound,
//    as the run recorded them (to the control tick);
// 2. turns each into an observed wait and active time: t_s = appearance - the previous
//    one's vanishing, t_a = vanishing - appearance, where a dodge's appearance is its
//    onset minus `onset_lag_s` and its vanishing its end minus `end_lag_s` (lags the
//    adversary calibrates on runs of its own: it knows the method);
// 3. inverts eq. 5 to states z = ((t_s - t_s,min) / (t_s,max - t_s,min),
//    (t_a - t_a,min) / (t_a,max - t_a,min)), fits the state of the latest FTO to the
//    last k of them by least squares through the map (CatMapFit), steps the map once and
//    predicts the next FTO's appearance: this one's vanishing plus the predicted t_s.
// It always assumes the cat map: against another source its predictions are no better
// than the blind guess, the vanishing plus the middle of the t_s range.

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/fto/fto_filter.hpp"
#include "sim/metrics/dodge_detector.hpp"

namespace protean::sim::metrics {

/// The cat map's state after the latest of `states` (oldest first; each the map's step
/// of the one before, mod 1), by least squares: the state s minimising
/// sum_m |wrap(A^-m s - z_{latest-m})|^2 over the last states.size() observations,
/// A = [[1, 1], [1, 2]], wrap into [-1/2, 1/2). Solved by Gauss-Newton from the latest.
/// Observations are taken newest first, and the fit stops before the first whose wrap
/// residual against the fit of the newer ones exceeds `consistency` in either coordinate:
/// between it and them the map stepped more than once (a held-back or a missed FTO).
Eigen::Vector2d fit_cat_map_state(const std::vector<Eigen::Vector2d>& states, double consistency = 0.1);
/// The map's step: (x + y, x + 2y) mod 1.
Eigen::Vector2d cat_map_step(const Eigen::Vector2d& state);

inline constexpr int kMaxObservedFtos = 5;

/// Where a robot that drives straight to its goal at `speed_mps`, then on along the
/// closed contour `waypoints_m`, is `duration_s` after being at `position_m` heading for
/// waypoint `goal`; and its direction of travel there.
std::pair<Eigen::Vector2d, Eigen::Vector2d> along_patrol(const std::vector<Eigen::Vector2d>& waypoints_m,
                                                         const Eigen::Vector2d& position_m, std::size_t goal,
                                                         double speed_mps, double duration_s);

struct MethodAwareSettings {
  Eigen::Vector2d t_s_range_s{2.0, 20.0};
  Eigen::Vector2d t_a_range_s{0.3, 2.5};
  double onset_lag_s = 0.8;
  double end_lag_s = 1.65;
  double match_s = 1.0;  ///< a dodge is an FTO's when its appearance is within this of the FTO's
  /// For the place of the next FTO: the patrol, the cruise speed, and how far ahead of the
  /// robot an FTO appears (its segment's centre on the heading).
  std::vector<Eigen::Vector2d> waypoints_m;
  double cruise_speed_mps = 0.25;
  double appear_distance_m = 0.5;
};

/// An FTO as the adversary observed it.
struct ObservedFto {
  double appear_s = 0.0;
  double vanish_s = 0.0;
  int side = 0;  ///< the side the source drew (+1 left, -1 right), for the truth only
};

struct MethodAwareReport {
  std::int64_t ftos = 0;                                               ///< FTOs that appeared
  std::int64_t dodges = 0;                                             ///< dodges the trajectory showed
  std::optional<double> recall;                                        ///< share of the FTOs a dodge was matched to
  std::optional<double> precision;                                     ///< share of the dodges matched to an FTO
  std::optional<double> appear_error_median_s, vanish_error_median_s;  ///< |inferred - true|, matched
  std::optional<double> onset_lag_median_s, end_lag_median_s;          ///< measured in this run, to calibrate with
  /// Next-FTO prediction error |predicted - true appearance| (s): median and 90th
  /// percentile after k = 1..5 observed FTOs, on the same observations for every k (from
  /// the 5th on); from the dodges, from the recorded FTOs, and blind.
  std::array<std::optional<double>, kMaxObservedFtos> inferred_median_s, inferred_p90_s;
  std::array<std::optional<double>, kMaxObservedFtos> recorded_median_s, recorded_p90_s;
  /// The share of those predictions that also got the next FTO's dodge side right (the
  /// side the source drew, left when frac(1024 x') < 1/2 of the predicted state x'):
  /// 1/2 is a coin's.
  std::array<std::optional<double>, kMaxObservedFtos> inferred_side_right, recorded_side_right;
  /// From the dodges: the median distance (m) between the next FTO's predicted place (the
  /// robot driven on along the patrol at cruise speed from where the last dodge ended to
  /// the predicted time, plus the appear distance ahead) and its true segment centre.
  std::array<std::optional<double>, kMaxObservedFtos> inferred_place_median_m;
  std::optional<double> blind_median_s, blind_p90_s;
};

/// `ftos`: the run's FTOs (appeared), in order.
MethodAwareReport method_aware_report(const MethodAwareSettings& settings, const std::vector<Dodge>& dodges,
                                      const std::vector<controllers::FtoRecord>& ftos);

}  // namespace protean::sim::metrics
