#include "controllers/strategy/additional_waypoints.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/fto/fto_source.hpp"

namespace protean::controllers {

namespace {

double path_length_m(const Eigen::Vector2d& from_m, const std::vector<Eigen::Vector2d>& via,
                     const Eigen::Vector2d& to_m) {
  double length = 0.0;
  Eigen::Vector2d at = from_m;
  for (const auto& q : via) {
    length += (q - at).norm();
    at = q;
  }
  return length + (to_m - at).norm();
}

std::vector<Eigen::Vector2d> placed(const Eigen::Vector2d& from_m, const Eigen::Vector2d& u, const Eigen::Vector2d& n,
                                    const std::vector<double>& along_m, const std::vector<double>& lateral_m,
                                    double scale) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t j = 0; j < along_m.size(); ++j) points.push_back(from_m + along_m[j] * u + scale * lateral_m[j] * n);
  return points;
}

}  // namespace

std::vector<Eigen::Vector2d> additional_waypoints(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                                                  Eigen::Vector2d& state, const AwgSettings& settings) {
  const Eigen::Vector2d side = to_m - from_m;
  const double d = side.norm();
  if (d <= 0.0 || settings.spacing_m <= 0.0) return {};
  const auto m = static_cast<std::size_t>(std::max(0.0, std::round(d / settings.spacing_m) - 1.0));
  const double w = d / static_cast<double>(m + 1);
  const Eigen::Vector2d u = side / d;
  const Eigen::Vector2d n(-u.y(), u.x());
  std::vector<double> along_m, lateral_m;
  for (std::size_t j = 1; j <= m; ++j) {
    state = CatMapSource::step(state);
    along_m.push_back((static_cast<double>(j) + 0.5 * (state.x() - 0.5)) * w);
    lateral_m.push_back(settings.lambda_m * (2.0 * state.y() - 1.0));
  }
  // The budget: one factor on every offset, found by bisection (the length grows with it).
  const double longest_m = (1.0 + settings.budget_pct / 100.0) * d;
  double scale = 1.0;
  if (path_length_m(from_m, placed(from_m, u, n, along_m, lateral_m, 1.0), to_m) > longest_m) {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (path_length_m(from_m, placed(from_m, u, n, along_m, lateral_m, mid), to_m) > longest_m ? hi : lo) = mid;
    }
    scale = lo;
  }
  std::vector<Eigen::Vector2d> points = placed(from_m, u, n, along_m, lateral_m, scale);
  const Eigen::Vector2d lo_m = settings.workspace.min_m.array() + settings.margin_m;
  const Eigen::Vector2d hi_m = settings.workspace.max_m.array() - settings.margin_m;
  for (auto& q : points) q = q.cwiseMax(lo_m).cwiseMin(hi_m);
  return points;
}

AdditionalWaypoints::AdditionalWaypoints(const AwgSettings& settings, const Eigen::Vector2d& seed_xy, double reach_m)
    : settings_(settings), state_(seed_xy), reach_m_(reach_m) {}

void AdditionalWaypoints::on_goal(std::size_t, const Eigen::Vector2d& goal_m, const Eigen::Vector2d& position_m,
                                  double) {
  // The side runs from where the robot reached the last waypoint (the start at first).
  side_from_m_ = position_m;
  const Eigen::Vector2d side = goal_m - position_m;
  side_u_ = side.norm() > 0.0 ? Eigen::Vector2d(side.normalized()) : Eigen::Vector2d(1.0, 0.0);
  pending_ = additional_waypoints(position_m, goal_m, state_, settings_);
  along_m_.clear();
  for (const auto& q : pending_) along_m_.push_back((q - position_m).dot(side_u_));
}

Eigen::Vector2d AdditionalWaypoints::steer_goal(const FilterContext& context) {
  const Eigen::Vector2d p = context.pose.position_m();
  const double along = (p - side_from_m_).dot(side_u_);
  // An extra waypoint is done when reached or when the robot is past it along the side.
  while (!pending_.empty() && ((pending_.front() - p).norm() <= reach_m_ || along >= along_m_.front())) {
    pending_.erase(pending_.begin());
    along_m_.erase(along_m_.begin());
  }
  // The mission comes first: the one the robot was making for when the avoider began to go
  // round a real obstacle is dropped (it may lie inside the obstacle), once per way round.
  if (context.avoiding && !dropped_while_avoiding_ && !pending_.empty()) {
    pending_.erase(pending_.begin());
    along_m_.erase(along_m_.begin());
    dropped_while_avoiding_ = true;
  }
  if (!context.avoiding) dropped_while_avoiding_ = false;
  return pending_.empty() ? context.goal_m : pending_.front();
}

}  // namespace protean::controllers
