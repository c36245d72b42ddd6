#include "sim/metrics/adversary.hpp"

#include <cmath>

#include "controllers/core/types.hpp"

namespace protean::sim::metrics {

std::string_view to_string(Predictor predictor) {
  return predictor == Predictor::constant_velocity ? "constant_velocity" : "constant_turn_rate";
}

std::optional<Eigen::Vector2d> predict(const Track& track, std::size_t k, int lead_steps, Predictor predictor) {
  const std::size_t w = kEstimationWindow;
  const auto& p = track.position_m;
  if (k < 2 * w || k >= p.size()) return std::nullopt;
  return predict_from(p[k], p[k - w], p[k - 2 * w], track.dt_s, lead_steps, predictor);
}

Extrapolation::Extrapolation(const Eigen::Vector2d& p_k, const Eigen::Vector2d& p_k_w, const Eigen::Vector2d& p_k_2w,
                             double dt_s, Predictor predictor)
    : p_k_(p_k), dt_s_(dt_s) {
  const double window_s = static_cast<double>(kEstimationWindow) * dt_s;
  v_ = (p_k - p_k_w) / window_s;
  if (predictor == Predictor::constant_velocity) return;
  const Eigen::Vector2d v_before = (p_k_w - p_k_2w) / window_s;
  speed_ = v_.norm();
  if (speed_ < 1e-6 || v_before.norm() < 1e-6) return;
  const double heading = std::atan2(v_.y(), v_.x());
  rate_ = controllers::wrap_angle(heading - std::atan2(v_before.y(), v_before.x())) / window_s;
  if (std::abs(rate_) < 1e-9) return;
  // The window's velocity is its chord's: start the arc half a window back in heading.
  arc_ = true;
  h0_ = heading + 0.5 * rate_ * window_s;
  sin_h0_ = std::sin(h0_);
  cos_h0_ = std::cos(h0_);
}

Eigen::Vector2d Extrapolation::at(int lead_steps) const {
  const double lead_s = lead_steps * dt_s_;
  if (!arc_) return p_k_ + v_ * lead_s;
  const double h1 = h0_ + rate_ * lead_s;
  return p_k_ + (speed_ / rate_) * Eigen::Vector2d(std::sin(h1) - sin_h0_, cos_h0_ - std::cos(h1));
}

Eigen::Vector2d predict_from(const Eigen::Vector2d& p_k, const Eigen::Vector2d& p_k_w, const Eigen::Vector2d& p_k_2w,
                             double dt_s, int lead_steps, Predictor predictor) {
  return Extrapolation(p_k, p_k_w, p_k_2w, dt_s, predictor).at(lead_steps);
}

std::vector<double> prediction_errors(const Track& track, int lead_steps, Predictor predictor) {
  std::vector<double> errors;
  const auto& p = track.position_m;
  for (std::size_t k = 0; k + static_cast<std::size_t>(lead_steps) < p.size(); ++k) {
    if (const auto guess = predict(track, k, lead_steps, predictor)) {
      errors.push_back((*guess - p[k + static_cast<std::size_t>(lead_steps)]).norm());
    }
  }
  return errors;
}

std::optional<double> firing_solution_fraction(const Track& track, int aim_steps, double hit_radius_m,
                                               Predictor predictor) {
  std::size_t tries = 0;
  std::size_t solutions = 0;
  const auto& p = track.position_m;
  for (std::size_t k = 0; k + static_cast<std::size_t>(aim_steps) < p.size(); ++k) {
    if (!predict(track, k, 1, predictor)) continue;
    ++tries;
    bool hit = true;
    for (int j = 1; j <= aim_steps && hit; ++j) {
      hit = (*predict(track, k, j, predictor) - p[k + static_cast<std::size_t>(j)]).norm() < hit_radius_m;
    }
    solutions += hit;
  }
  if (tries == 0) return std::nullopt;
  return static_cast<double>(solutions) / static_cast<double>(tries);
}

std::vector<double> straight_segment_durations(const Track& track, double threshold_rad, double min_speed_mps,
                                               double min_duration_s) {
  std::vector<double> durations;
  auto keep = [&](double d) {
    if (d >= min_duration_s) durations.push_back(d);
  };
  const std::size_t w = kEstimationWindow;
  const auto& p = track.position_m;
  std::optional<double> start_heading;
  std::size_t start = 0;
  for (std::size_t k = w; k < p.size(); ++k) {
    const Eigen::Vector2d d = p[k] - p[k - w];
    const bool moving = d.norm() / (static_cast<double>(w) * track.dt_s) >= min_speed_mps;
    if (!moving) {
      if (start_heading && k > start) keep(static_cast<double>(k - start) * track.dt_s);
      start_heading.reset();
      continue;
    }
    const double heading = std::atan2(d.y(), d.x());
    if (!start_heading) {
      start_heading = heading;
      start = k;
    } else if (std::abs(controllers::wrap_angle(heading - *start_heading)) > threshold_rad) {
      keep(static_cast<double>(k - start) * track.dt_s);
      start_heading = heading;
      start = k;
    }
  }
  return durations;
}

}  // namespace protean::sim::metrics
