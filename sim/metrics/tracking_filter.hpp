#pragma once
// The tracking field's standard filters, as an adversary would run them on the robot's
// observed position (Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to
// Tracking and Navigation", Wiley 2001; BLK below):
// * a Kalman filter with the continuous white-noise acceleration model, "constant
//   velocity" (BLK 6.2.2), process noise PSD q in m^2/s^3;
// * a Kalman filter with the continuous Wiener-process acceleration model, "constant
//   acceleration" (BLK 6.2.3), q in m^2/s^5;
// * an extended Kalman filter with the coordinated turn of unknown turn rate (BLK
//   11.7.1), state [x, y, vx, vy, omega], PSDs on the velocity (m^2/s^3) and the turn
//   rate (rad^2/s^3);
// * an IMM (Blom & Bar-Shalom, IEEE Trans. Automatic Control 33(8), 1988; BLK 11.6.6) of
//   two models in the state [x, y, vx, vy, omega]: constant velocity (omega left as it
//   is, unused) and the coordinated turn with unknown turn rate (BLK 11.7.1, an extended
//   Kalman filter), Markov switching with a mean sojourn time per model.
// Each is started from its first measurements by differencing (BLK 5.5.3: two points,
// three for constant acceleration) and forecasts the position at any lead from its
// estimate now, with no further measurement. Exact formulas in docs/metrics.md.

#include <array>
#include <span>
#include <string_view>
#include <variant>

#include <Eigen/Core>

#include "sim/metrics/gain_schedule.hpp"

namespace protean::sim::metrics {

enum class FilterModel {
  kalman_cv,  ///< Kalman filter, constant velocity
  kalman_ca,  ///< Kalman filter, constant acceleration
  ekf_ct,     ///< extended Kalman filter, coordinated turn
  imm,        ///< IMM: constant velocity + coordinated turn
};
std::string_view to_string(FilterModel model);

/// The noises a filter assumes.
struct FilterNoise {
  double dt_s = 0.05;           ///< time between measurements (s)
  double measurement_m = 0.05;  ///< standard deviation of each measured coordinate (m)
  double cv_q = 0.001;          ///< kalman_cv: the white-noise acceleration's PSD (m^2/s^3)
  double ca_q = 0.0001;         ///< kalman_ca: the Wiener-process acceleration's PSD (m^2/s^5)
  double ct_q = 0.0001;         ///< ekf_ct and the IMM's turn: PSD on the velocity (m^2/s^3)
  double turn_rate_q = 0.001;   ///< ekf_ct and the IMM's turn: PSD on the turn rate (rad^2/s^3)
  double imm_cv_q = 0.0001;     ///< IMM: the constant-velocity model's PSD (m^2/s^3)
  double imm_sojourn_s = 2.0;   ///< IMM: mean time in a model before switching (s)
};

/// A motion forecast from one estimate: position, velocity, acceleration, and a turn rate
/// (on an arc when `turn`, else on a parabola).
struct Motion {
  Eigen::Vector2d p_m{0.0, 0.0};
  Eigen::Vector2d v_mps{0.0, 0.0};
  Eigen::Vector2d a_mps2{0.0, 0.0};
  double omega_radps = 0.0;
  bool turn = false;
  /// Where it is `t_s` later.
  Eigen::Vector2d at(double t_s) const;
};

/// A filter's forecast: the weighted mean of its models' motions (one for a Kalman
/// filter; an IMM weighs each model's by the model's probability now).
struct Forecast {
  std::array<Motion, 2> motion;
  std::array<double, 2> weight{1.0, 0.0};
  int models = 1;
  Eigen::Vector2d at(double t_s) const;
};

/// A forecast's positions every `dt_s`: path[j - 1] is where it is j dt_s after its
/// start. An arc is stepped, its velocity turned each step, without a sine per point: the
/// same points as Forecast::at, to rounding.
void forecast_path(const Forecast& forecast, double dt_s, std::span<Eigen::Vector2d> path);

/// The same positions as forecast_path, computed so that no step waits on the last (an
/// arc's velocity turned by four steps at a time in four interleaved chains, each position
/// from its velocity): each within stepping_error_bound_m of forecast_path's, and of
/// Forecast::at.
void forecast_path_interleaved(const Forecast& forecast, double dt_s, std::span<Eigen::Vector2d> path);

/// A bound on how far forecast_path's position after `steps` steps of `dt_s` can lie from
/// Forecast::at(steps dt_s): the two compute the same motion in different orders, so they
/// differ by rounding only.
double stepping_error_bound_m(const Forecast& forecast, int steps, double dt_s);

class KalmanCv {
 public:
  explicit KalmanCv(const FilterNoise& noise);
  void update(const Eigen::Vector2d& z_m);
  bool ready() const { return seen_ >= 2; }
  Forecast forecast() const;

 private:
  FilterNoise noise_;
  int seen_ = 0;
  Eigen::Vector2d first_{0.0, 0.0};
  Eigen::Matrix<double, 4, 1> x_;  ///< [x, y, vx, vy]
  Eigen::Matrix<double, 4, 4> F_;
  GainSchedule<4> gains_;  ///< the covariance recursion, which the measurements do not enter
};

class KalmanCa {
 public:
  explicit KalmanCa(const FilterNoise& noise);
  void update(const Eigen::Vector2d& z_m);
  bool ready() const { return seen_ >= 3; }
  Forecast forecast() const;

 private:
  FilterNoise noise_;
  int seen_ = 0;
  std::array<Eigen::Vector2d, 2> earlier_;
  Eigen::Matrix<double, 6, 1> x_;  ///< [x, y, vx, vy, ax, ay]
  Eigen::Matrix<double, 6, 6> F_;
  GainSchedule<6> gains_;  ///< the covariance recursion, which the measurements do not enter
};

class EkfCt {
 public:
  using State = Eigen::Matrix<double, 5, 1>;  ///< [x, y, vx, vy, omega]
  using Covariance = Eigen::Matrix<double, 5, 5>;
  explicit EkfCt(const FilterNoise& noise);
  void update(const Eigen::Vector2d& z_m);
  bool ready() const { return seen_ >= 2; }
  Forecast forecast() const;

 private:
  FilterNoise noise_;
  int seen_ = 0;
  Eigen::Vector2d first_{0.0, 0.0};
  State x_;
  Covariance P_;
  Covariance Q_;  ///< the process noise over a step
};

class ImmCvCt {
 public:
  using State = Eigen::Matrix<double, 5, 1>;  ///< [x, y, vx, vy, omega]
  using Covariance = Eigen::Matrix<double, 5, 5>;
  explicit ImmCvCt(const FilterNoise& noise);
  void update(const Eigen::Vector2d& z_m);
  bool ready() const { return seen_ >= 2; }
  Forecast forecast() const;
  /// The models' probabilities now: [constant velocity, coordinated turn].
  const std::array<double, 2>& probabilities() const { return mu_; }

 private:
  FilterNoise noise_;
  int seen_ = 0;
  Eigen::Vector2d first_{0.0, 0.0};
  std::array<State, 2> x_;
  std::array<Covariance, 2> P_;
  std::array<double, 2> mu_{0.5, 0.5};
  double stay_ = 0.975;          ///< probability of staying in a model over one step
  std::array<Covariance, 2> Q_;  ///< each model's process noise over a step
};

/// Any of the filters, by model.
class TrackingFilter {
 public:
  TrackingFilter(FilterModel model, const FilterNoise& noise);
  void update(const Eigen::Vector2d& z_m);
  bool ready() const;
  Forecast forecast() const;
  FilterModel model() const { return model_; }

 private:
  FilterModel model_;
  std::variant<KalmanCv, KalmanCa, EkfCt, ImmCvCt> filter_;
};

}  // namespace protean::sim::metrics
