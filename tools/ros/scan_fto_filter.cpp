#include "tools/ros/scan_fto_filter.hpp"

#include <cmath>
#include <limits>

#include "controllers/core/angles.hpp"
#include "controllers/mission/patrol_mission.hpp"
#include "controllers/plugins/plugin_registry.hpp"
#include "sim/sensor/scan_frame.hpp"
#include "sim/text/number_format.hpp"

namespace protean::ros_bridge {

namespace {
constexpr double kPoseMemoryS = 5.0;  ///< poses kept behind the newest

std::string seconds(double s) { return sim::format_number(std::round(s * 1e9) / 1e9) + " s"; }

/// Why `scan` is not a scan protean can read, if it is not.
std::optional<std::string> malformed(const msg::LaserScan& scan) {
  const std::size_t n = scan.ranges.size();
  if (n == 0) return "it has no rays (ranges is empty)";
  if (!scan.intensities.empty() && scan.intensities.size() != n)
    return std::to_string(scan.intensities.size()) + " intensities for " + std::to_string(n) + " ranges";
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_max) || !std::isfinite(scan.angle_increment))
    return "an angle that is not a number";
  if (n > 1) {
    if (scan.angle_increment == 0.0f) return "angle_increment is 0 with " + std::to_string(n) + " rays";
    const double last = static_cast<double>(scan.angle_min) + static_cast<double>(n - 1) * scan.angle_increment;
    if (std::abs(last - static_cast<double>(scan.angle_max)) > 0.5 * std::abs(scan.angle_increment) + 1e-6)
      return "angle_max " + sim::format_number(scan.angle_max) +
             " is not angle_min + (n - 1) angle_increment = " + sim::format_number(last) + " for its " +
             std::to_string(n) + " rays";
  }
  if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_min < 0.0f ||
      !(scan.range_max > scan.range_min))
    return "range limits [" + sim::format_number(scan.range_min) + ", " + sim::format_number(scan.range_max) +
           "] that are not 0 <= range_min < range_max";
  return std::nullopt;
}
}  // namespace

ScanFtoFilter::ScanFtoFilter(const sim::Scenario& scenario, double max_pose_gap_s)
    : scenario_(scenario), max_pose_gap_s_(max_pose_gap_s) {
  // The injector as a run builds it (controllers/plugins/plugin_registry.hpp).
  const controllers::PluginContext context{scenario_.controller,
                                           scenario_.fto,
                                           scenario_.strategy,
                                           {},
                                           static_cast<std::uint64_t>(scenario_.seed),
                                           {},
                                           {scenario_.workspace.min_m, scenario_.workspace.max_m},
                                           scenario_.workspace.fence};
  injector_ = controllers::make_fto_injector(context, scenario_.fto);
  mission_ = std::make_unique<controllers::PatrolMission>(scenario_.mission, scenario_.robot.start_position_m);
}

ScanFtoFilter::~ScanFtoFilter() = default;

std::optional<std::string> ScanFtoFilter::add_pose(double stamp_s, const controllers::Pose2& pose) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.yaw_rad))
    return "a pose that is not a number";
  if (!poses_.empty() && stamp_s <= poses_.back().first)
    return "a pose stamped " + seconds(stamp_s) + ", not after the newest (" + seconds(poses_.back().first) + ")";
  poses_.emplace_back(stamp_s, pose);
  while (poses_.size() > 2 && poses_.front().first < stamp_s - kPoseMemoryS) poses_.pop_front();
  return std::nullopt;
}

std::optional<controllers::Pose2> ScanFtoFilter::pose_at(double stamp_s) const {
  if (poses_.empty() || stamp_s < poses_.front().first) return std::nullopt;
  if (stamp_s >= poses_.back().first) {
    if (stamp_s - poses_.back().first > max_pose_gap_s_) return std::nullopt;
    return poses_.back().second;
  }
  std::size_t b = 1;
  while (poses_[b].first < stamp_s) ++b;
  const auto& [tb, pb] = poses_[b];
  if (tb == stamp_s) return pb;
  const auto& [ta, pa] = poses_[b - 1];
  const double w = (stamp_s - ta) / (tb - ta);
  return controllers::Pose2{pa.x_m + w * (pb.x_m - pa.x_m), pa.y_m + w * (pb.y_m - pa.y_m),
                            controllers::wrap_angle(pa.yaw_rad + w * controllers::wrap_angle(pb.yaw_rad - pa.yaw_rad))};
}

ScanFtoFilter::Result ScanFtoFilter::filter(const msg::LaserScan& scan) {
  Result result;
  const double stamp_s = scan.header.stamp.toSec();
  if (const auto why = malformed(scan)) {
    result.refusal = "scan refused: " + *why;
    return result;
  }
  if (last_scan_s_ && stamp_s <= *last_scan_s_) {
    result.refusal = "scan refused: stamped " + seconds(stamp_s) + ", not after the last scan (" +
                     seconds(*last_scan_s_) + "): out of order or repeated";
    return result;
  }
  const auto pose = pose_at(stamp_s);
  if (!pose) {
    result.refusal = poses_.empty() ? "scan refused: no pose yet"
                     : stamp_s < poses_.front().first
                         ? "scan refused: stamped " + seconds(stamp_s) + ", older than every pose kept (from " +
                               seconds(poses_.front().first) + ")"
                         : "scan refused: stamped " + seconds(stamp_s) + ", but the newest pose is " +
                               seconds(stamp_s - poses_.back().first) + " older (at most " + seconds(max_pose_gap_s_) +
                               ")";
    return result;
  }
  if (!start_s_) start_s_ = stamp_s;
  last_scan_s_ = stamp_s;
  const double t_s = stamp_s - *start_s_;

  // The scan as protean reads one: a miss (NaN, +inf, beyond range_max) at the maximum
  // range, a reading nearer than range_min (-inf included) at range_min.
  // The mount is the scenario's; the limits are the laser's own.
  const std::size_t n = scan.ranges.size();
  sim::begin_scan(scenario_.sensor, t_s, n, work_);
  work_.max_range_m = scan.range_max;
  work_.min_range_m = scan.range_min;
  for (std::size_t i = 0; i < n; ++i) {
    work_.angle_rad[i] =
        work_.mount_yaw_rad + (static_cast<double>(scan.angle_min) + static_cast<double>(i) * scan.angle_increment);
    const float r = scan.ranges[i];
    work_.range_m[i] = std::isnan(r) || r > scan.range_max ? work_.max_range_m
                       : r < scan.range_min                ? work_.min_range_m
                                                           : static_cast<double>(r);
  }
  const std::vector<double> before = work_.range_m;
  mission_->update(pose->position_m(), t_s);
  const controllers::FilterContext context{t_s, *pose, mission_->goal_m(), false, 0.0};
  injector_->apply(context, work_);

  msg::LaserScan out = scan;
  for (std::size_t i = 0; i < n; ++i) {
    if (work_.range_m[i] < before[i]) out.ranges[i] = static_cast<float>(work_.range_m[i]);
  }
  result.scan = std::move(out);
  result.fto = injector_->active_index();
  ++filtered_;
  return result;
}

}  // namespace protean::ros_bridge
