#pragma once
// A control baseline: random heading offsets for random times, with no obstacle and no
// chaos. A seeded std::mt19937_64 draws the wait before each offset (uniform in
// jitter_gap_range_s), how long it lasts (jitter_hold_range_s) and its side (fair); while
// it lasts the avoider steers for the goal turned about the robot's position at its start
// by +-intensity * jitter_angle_deg (kept inside the workspace). An offset whose time comes
// while the avoider is going round a real obstacle is skipped; a new goal ends one.

#include <cstdint>
#include <optional>
#include <random>

#include <Eigen/Core>

#include "controllers/mission/workspace.hpp"
#include "controllers/strategy/strategy.hpp"

namespace protean::controllers {

class HeadingJitter final : public Strategy {
 public:
  HeadingJitter(double angle_rad, const Eigen::Vector2d& gap_range_s, const Eigen::Vector2d& hold_range_s,
                std::uint64_t seed, const Workspace& workspace);
  void on_goal(std::size_t goal, const Eigen::Vector2d& goal_m, const Eigen::Vector2d& position_m, double t_s) override;
  Eigen::Vector2d steer_goal(const FilterContext& context) override;

 private:
  double draw(const Eigen::Vector2d& range);

  double angle_rad_;
  Eigen::Vector2d gap_range_s_;
  Eigen::Vector2d hold_range_s_;
  std::mt19937_64 rng_;
  Workspace workspace_;
  double next_start_s_ = 0.0;
  double end_s_ = 0.0;
  std::optional<Eigen::Vector2d> target_m_;  ///< the turned goal while an offset lasts
};

}  // namespace protean::controllers
