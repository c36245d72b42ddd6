#pragma once
// What a sniper faces: an observer that sees the robot's position at a fixed rate and
// predicts where it will be `lead_s` ahead; how wrong that is, and how often the
// prediction stays within a hit radius over a whole aim window. These whole-track
// functions are the definitions; runs measure with adversary_observer.hpp, which streams
// the same computation in constant memory and is tested against them.

#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

/// Positions observed every `dt_s` seconds.
struct Track {
  double dt_s = 0.05;
  std::vector<Eigen::Vector2d> position_m;
};

enum class Predictor {
  constant_velocity,   ///< straight on at the velocity of the last window
  constant_turn_rate,  ///< on an arc at the speed and turn rate of the last windows
};
std::string_view to_string(Predictor predictor);

/// Samples the observer uses to estimate velocity (a 0.25 s window at 20 Hz).
inline constexpr int kEstimationWindow = 5;

/// Where `predictor`, seeing samples up to `k`, expects the robot `lead_steps` later.
std::optional<Eigen::Vector2d> predict(const Track& track, std::size_t k, int lead_steps, Predictor predictor);

/// What `predictor` reads from the three samples it uses (at k, k - w and k - 2w, w =
/// kEstimationWindow), estimated once, to extrapolate to any lead.
class Extrapolation {
 public:
  Extrapolation() = default;
  Extrapolation(const Eigen::Vector2d& p_k, const Eigen::Vector2d& p_k_w, const Eigen::Vector2d& p_k_2w, double dt_s,
                Predictor predictor);
  /// Where the robot is expected `lead_steps` samples after k.
  Eigen::Vector2d at(int lead_steps) const;
  /// Whether at(j) lies within `radius_m` of truth(j) for every j in 1..steps (strictly,
  /// as |at(j) - truth(j)| < radius_m decides it). An arc is stepped without a sine per
  /// point; where a stepped point is too near the radius for its rounding to be ignored,
  /// at(j) decides. The verdict is at()'s.
  template <typename Truth>
  bool within(double radius_m, int steps, const Truth& truth) const;

 private:
  Eigen::Vector2d p_k_{0.0, 0.0};
  Eigen::Vector2d v_{0.0, 0.0};
  double dt_s_ = 0.0;
  bool arc_ = false;  ///< on an arc (else straight on at v_)
  double speed_ = 0.0, rate_ = 0.0, h0_ = 0.0, sin_h0_ = 0.0, cos_h0_ = 0.0;
};

template <typename Truth>
bool Extrapolation::within(double radius_m, int steps, const Truth& truth) const {
  if (!arc_) {
    for (int j = 1; j <= steps; ++j) {
      if (!((at(j) - truth(j)).norm() < radius_m)) return false;
    }
    return true;
  }
  // On the arc: the heading's sine and cosine turned by rate dt a step. Their rounding,
  // and at()'s, stay far below `slack` (a few ulps a step of the arc's size).
  const double radius_of_turn_m = speed_ / rate_;
  const double turn = rate_ * dt_s_;
  const double sin_turn = std::sin(turn), cos_turn = std::cos(turn);
  double sin_h = sin_h0_, cos_h = cos_h0_;
  const double size = 1.0 + p_k_.norm() + std::abs(radius_of_turn_m) * (1.0 + std::abs(h0_) + std::abs(turn) * steps);
  for (int j = 1; j <= steps; ++j) {
    const double s = sin_h * cos_turn + cos_h * sin_turn;
    cos_h = cos_h * cos_turn - sin_h * sin_turn;
    sin_h = s;
    const Eigen::Vector2d stepped = p_k_ + radius_of_turn_m * Eigen::Vector2d(sin_h - sin_h0_, cos_h0_ - cos_h);
    const double off_m = (stepped - truth(j)).norm();
    const double slack = 1e-11 * size * j;
    if (off_m < radius_m - slack) continue;
    if (off_m >= radius_m + slack) return false;
    if (!((at(j) - truth(j)).norm() < radius_m)) return false;
  }
  return true;
}

/// The same for one lead.
Eigen::Vector2d predict_from(const Eigen::Vector2d& p_k, const Eigen::Vector2d& p_k_w, const Eigen::Vector2d& p_k_2w,
                             double dt_s, int lead_steps, Predictor predictor);

/// Prediction errors (m) over the whole track for a lead of `lead_steps` samples.
std::vector<double> prediction_errors(const Track& track, int lead_steps, Predictor predictor);

/// Fraction of observation times at which the predictions for every sample of the next
/// `aim_steps` stay within `hit_radius_m` of where the robot really is.
std::optional<double> firing_solution_fraction(const Track& track, int aim_steps, double hit_radius_m,
                                               Predictor predictor);

/// Durations (s) of straight runs: a run ends when the heading of motion has turned more
/// than `threshold_rad` from its start. Samples slower than `min_speed_mps` (stops, turns
/// in place) end a run and start none. Runs shorter than `min_duration_s` are pieces of
/// a curve (the heading window straddling a turn) and are left out.
std::vector<double> straight_segment_durations(const Track& track, double threshold_rad, double min_speed_mps = 0.05,
                                               double min_duration_s = 0.5);

}  // namespace protean::sim::metrics
