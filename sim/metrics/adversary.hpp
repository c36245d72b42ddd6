#pragma once
// What a sniper faces: an observer that sees the robot's position at a fixed rate and
// predicts where it will be `lead_s` ahead; how wrong that is, and how often the
// prediction stays within a hit radius over a whole aim window. These whole-track
// functions are the definitions; runs measure with adversary_observer.hpp, which streams
// the same computation in constant memory and is tested against them.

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
  Extrapolation(const Eigen::Vector2d& p_k, const Eigen::Vector2d& p_k_w, const Eigen::Vector2d& p_k_2w, double dt_s,
                Predictor predictor);
  /// Where the robot is expected `lead_steps` samples after k.
  Eigen::Vector2d at(int lead_steps) const;

 private:
  Eigen::Vector2d p_k_;
  Eigen::Vector2d v_;
  double dt_s_;
  bool arc_ = false;  ///< on an arc (else straight on at v_)
  double speed_ = 0.0, rate_ = 0.0, h0_ = 0.0, sin_h0_ = 0.0, cos_h0_ = 0.0;
};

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
