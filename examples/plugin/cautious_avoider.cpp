// An avoider: straight at the goal (protean's steer_toward), slowing down as the nearest
// hit ahead comes closer and turning toward the freer side when it is close. Not a
// complete avoider (it has no way round a concave obstacle): an example of the interface.
#include <algorithm>
#include <cmath>

#include "controllers/plugins/plugin_registry.hpp"

namespace {

using protean::controllers::DriveCommand;
using protean::controllers::PluginContext;
using protean::controllers::Pose2;
using protean::controllers::RangeScan;

class CautiousAvoider final : public protean::controllers::Avoider {
 public:
  explicit CautiousAvoider(const PluginContext& context)
      : steering_(context.steering),
        stop_m_(context.controller.params.count("stop_m") ? context.controller.params.at("stop_m") : 0.25) {}

  DriveCommand step(const Pose2& pose, const RangeScan& scan, const Eigen::Vector2d& goal_m, double) override {
    // The nearest hit within 45 degrees of straight ahead, and which side is freer.
    double nearest_m = scan.max_range_m, left_m = 0.0, right_m = 0.0;
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
      const double angle = scan.mount_yaw_rad + scan.angle_rad[i];
      if (std::abs(angle) < 0.785) nearest_m = std::min(nearest_m, scan.range_m[i]);
      (angle > 0.0 ? left_m : right_m) += scan.range_m[i];
    }
    const double scale = std::clamp((nearest_m - stop_m_) / (scan.max_range_m - stop_m_), 0.0, 1.0);
    DriveCommand command = protean::controllers::steer_toward(pose, goal_m, steering_, std::max(scale, 0.2));
    blocked_ = nearest_m < stop_m_;
    if (blocked_) command = {0.0, left_m >= right_m ? steering_.max_yaw_rate_radps : -steering_.max_yaw_rate_radps};
    return command;
  }
  std::string_view mode() const override { return blocked_ ? "turn_away" : "cautious"; }
  bool avoiding() const override { return blocked_; }

 private:
  protean::controllers::GoToGoalConfig steering_;
  double stop_m_;
  bool blocked_ = false;
};

}  // namespace

PROTEAN_REGISTER_AVOIDER(CautiousAvoider, "example_cautious", "to the goal, slowing for hits ahead (example plugin)");
