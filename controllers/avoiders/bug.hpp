#pragma once
// The simplest sensor-based avoiders, to show FTOs work with any of them:
//   Bug0: straight at the goal; when blocked, follow the boundary (obstacle on the
//         left) until the way to the goal is clear.
//   Bug2: straight along the m-line (from where the goal was set to the goal); when
//         blocked, follow the boundary until back on the m-line closer to the goal
//         than where following began, with the way clear.

#include <optional>

#include <Eigen/Core>

#include "controllers/avoiders/boundary_follower.hpp"
#include "controllers/avoiders/speed_guard.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/controller_config.hpp"

namespace protean::controllers {

class BugAvoider final : public Avoider {
 public:
  enum class Variant { bug0, bug2 };
  BugAvoider(Variant variant, const BugConfig& config, const GoToGoalConfig& steering, const BodyFootprint& body = {});
  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double t_s) override;
  void reset_goal() override;
  std::string_view mode() const override { return following_ ? "follow" : "to_goal"; }
  bool avoiding() const override { return following_; }

 private:
  DriveCommand decide(const Pose2& pose, const Eigen::Vector2d& goal_m);
  Variant variant_;
  BugConfig config_;
  GoToGoalConfig steering_;
  BoundaryFollower follower_;
  SpeedGuard guard_;
  ScanPoints points_;
  bool following_ = false;
  std::optional<Eigen::Vector2d> m_line_start_;
  double hit_distance_m_ = 0.0;
};

}  // namespace protean::controllers
