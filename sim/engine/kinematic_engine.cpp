#include "sim/engine/kinematic_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "controllers/core/angles.hpp"
#include "sim/sensor/range_sensor.hpp"
#include "sim/world/workspace_walls.hpp"

namespace protean::sim {

namespace {

/// The least rate every tick of the run falls on (each rate divides physics_hz, so this
/// does too).
std::int64_t run_tick_hz(const Scenario& scenario) {
  std::int64_t hz = 1;
  for (const std::int64_t rate : {scenario.sensor.rate_hz, scenario.controller.rate_hz,
                                  scenario.output.trajectory_rate_hz, scenario.output.frame_rate_hz}) {
    if (rate > 0) hz = std::lcm(hz, rate);
  }
  return hz;
}

}  // namespace

KinematicEngine::KinematicEngine(const Scenario& scenario)
    : description_(load_robot_description(scenario.robot)),
      footprint_(description_.footprint()),
      sensor_(scenario.sensor),
      ray_angles_rad_(ray_angles_rad(scenario.sensor.ray_count, scenario.sensor.fov_deg)),
      world_(solid_obstacles(scenario.workspace, scenario.obstacles)),
      step_hz_(run_tick_hz(scenario)),
      chassis_height_m_(-lowest_point_z(description_)),
      noise_(scenario.sensor, static_cast<std::uint64_t>(scenario.seed) ^ kSensorNoiseStream) {
  // The rays' angles in the robot frame, as the scan reports them, and their directions.
  const double mount_yaw_rad = controllers::deg_to_rad(sensor_.mount_yaw_deg);
  for (double& angle : ray_angles_rad_) {
    angle += mount_yaw_rad;
    ray_dirs_R_.emplace_back(std::cos(angle), std::sin(angle));
  }
  reach_m_ = 0.0;
  for (const double x :
       {footprint_.front_m - footprint_.turn_centre_x_m, -footprint_.back_m - footprint_.turn_centre_x_m})
    reach_m_ = std::max(reach_m_, std::hypot(x, footprint_.half_width_m));
  yaw_rad_ = controllers::deg_to_rad(scenario.robot.start_yaw_deg);
  const Eigen::Vector2d heading(std::cos(yaw_rad_), std::sin(yaw_rad_));
  axle_m_ = scenario.robot.start_position_m + footprint_.turn_centre_x_m * heading;
  touching_ = world_.distance_m(body_outline(axle_m_, yaw_rad_), 2.0 * kTouchM) < kTouchM;
}

void KinematicEngine::set_wheel_targets(const controllers::WheelSpeeds& targets) {
  const double limit = description_.max_wheel_speed_radps;
  const controllers::WheelSpeeds clamped{std::clamp(targets.left_radps, -limit, limit),
                                         std::clamp(targets.right_radps, -limit, limit)};
  command_ = controllers::command_from(clamped, drive_geometry());
}

namespace {

/// The axle's middle `t_s` along the arc of constant (v, w) from `axle_m` at heading `yaw_rad`.
Eigen::Vector2d along_arc(const Eigen::Vector2d& axle_m, double yaw_rad, double v, double w, double t_s) {
  const double turn = w * t_s;
  if (std::abs(turn) < 1e-9) {
    // The arc's chord, to second order in the turn.
    const double mid = yaw_rad + 0.5 * turn;
    return axle_m + v * t_s * Eigen::Vector2d(std::cos(mid), std::sin(mid));
  }
  const double radius = v / w;
  return axle_m + radius * Eigen::Vector2d(std::sin(yaw_rad + turn) - std::sin(yaw_rad),
                                           std::cos(yaw_rad) - std::cos(yaw_rad + turn));
}

}  // namespace

bool KinematicEngine::touches_during(double dt_s) const {
  if (world_.size() == 0) return false;
  const double v = command_.v_mps;
  const double w = command_.omega_radps;
  // No footprint corner moves faster than this: the time to close a gap of d is at least d / speed.
  const double fastest_mps = std::abs(v) + std::abs(w) * reach_m_;
  constexpr int kMaxAdvances = 256;
  double t = 0.0;
  for (int i = 0; i < kMaxAdvances; ++i) {
    const Eigen::Vector2d axle = along_arc(axle_m_, yaw_rad_, v, w, t);
    // Only gaps the body could close in what is left of the step matter.
    const double reachable_m = fastest_mps * (dt_s - t) + 2.0 * kTouchM;
    const double gap_m = world_.distance_m(body_outline(axle, yaw_rad_ + w * t), reachable_m);
    if (gap_m < kTouchM) return true;
    if (gap_m >= reachable_m) return false;
    // No overlap before the body could have closed the gap.
    t += gap_m / fastest_mps;
    if (t >= dt_s) return false;
  }
  // A graze within a hair of an outline for the whole step: counted as a touch.
  return true;
}

void KinematicEngine::step() {
  const double dt = 1.0 / static_cast<double>(step_hz_);
  const double v = command_.v_mps;
  const double w = command_.omega_radps;
  touching_ = touches_during(dt);
  axle_m_ = along_arc(axle_m_, yaw_rad_, v, w, dt);
  yaw_rad_ = std::remainder(yaw_rad_ + w * dt, 2.0 * std::numbers::pi);
  ++steps_;
}

void KinematicEngine::sense(controllers::RangeScan& scan) {
  const controllers::Pose2 p = pose();
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  const Eigen::Vector3d& mount = sensor_.mount_position_m;
  const Eigen::Vector2d origin_W =
      p.position_m() + Eigen::Vector2d(c * mount.x() - s * mount.y(), s * mount.x() + c * mount.y());
  const double height_m = chassis_height_m_ + mount.z();
  begin_scan(sensor_, time_s(), ray_angles_rad_.size(), scan);
  const std::size_t n = ray_angles_rad_.size();
  ray_dirs_W_.resize(n);
  ray_ranges_m_.assign(n, sensor_.max_range_m);  // an open workspace: every ray reads max range
  if (world_.size() > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& d = ray_dirs_R_[i];
      ray_dirs_W_[i] = {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
    }
    world_.cast_scan(origin_W, ray_dirs_W_, height_m, sensor_.max_range_m, ray_ranges_m_);
  }
  for (std::size_t i = 0; i < n; ++i) {
    double range = ray_ranges_m_[i];
    if (range < sensor_.max_range_m) range = std::max(range, sensor_.min_range_m);
    scan.angle_rad[i] = ray_angles_rad_[i];
    scan.range_m[i] = noise_.apply(range);
  }
}

void KinematicEngine::set_other_robots(std::span<const OtherRobot> others) {
  others_.resize(others.size());
  for (std::size_t i = 0; i < others.size(); ++i) {
    others_[i].polygon_m.assign(others[i].corners_W.begin(), others[i].corners_W.end());
    others_[i].bottom_m = -std::numeric_limits<double>::infinity();
    others_[i].top_m = std::numeric_limits<double>::infinity();
  }
  world_.set_movers(others_);
}

controllers::Pose2 KinematicEngine::pose() const {
  const Eigen::Vector2d heading(std::cos(yaw_rad_), std::sin(yaw_rad_));
  const Eigen::Vector2d p = axle_m_ - footprint_.turn_centre_x_m * heading;
  return {p.x(), p.y(), yaw_rad_};
}

BodyVelocity KinematicEngine::body_velocity() const {
  // The pose point sits turn_centre_x_m behind the axle: turning swings it sideways.
  // (+ 0.0: no "-0" in the files when it does not turn.)
  return {command_.v_mps, -footprint_.turn_centre_x_m * command_.omega_radps + 0.0, command_.omega_radps};
}

Eigen::Isometry3d KinematicEngine::chassis_transform() const {
  const controllers::Pose2 p = pose();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x_m, p.y_m, chassis_height_m_);
  return X;
}

Eigen::Isometry3d KinematicEngine::link_transform(int link_index) const {
  if (link_index == 0) return chassis_transform();
  return chassis_transform() * description_.links[static_cast<std::size_t>(link_index)].X_CJ;
}

std::array<Eigen::Vector2d, 4> KinematicEngine::body_outline(const Eigen::Vector2d& axle_m, double yaw_rad) const {
  const Eigen::Vector2d h(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d n(-h.y(), h.x());
  const Eigen::Vector2d c = axle_m - footprint_.turn_centre_x_m * h;  // the pose point
  const double f = footprint_.front_m, b = footprint_.back_m, s = footprint_.half_width_m;
  return {c + f * h - s * n, c + f * h + s * n, c - b * h + s * n, c - b * h - s * n};
}

}  // namespace protean::sim
