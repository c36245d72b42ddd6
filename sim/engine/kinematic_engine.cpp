#include "sim/engine/kinematic_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "controllers/core/angles.hpp"
#include "sim/sensor/range_sensor.hpp"
#include "sim/world/workspace_walls.hpp"

namespace protean::sim {

KinematicEngine::KinematicEngine(const Scenario& scenario)
    : description_(load_robot_description(scenario.robot)),
      footprint_(description_.footprint()),
      sensor_(scenario.sensor),
      ray_angles_rad_(ray_angles_rad(scenario.sensor.ray_count, scenario.sensor.fov_deg)),
      world_(solid_obstacles(scenario.workspace, scenario.obstacles)),
      physics_hz_(static_cast<double>(scenario.physics.physics_hz)),
      chassis_height_m_(-lowest_point_z(description_)),
      noise_(scenario.sensor, static_cast<std::uint64_t>(scenario.seed) ^ kSensorNoiseStream) {
  yaw_rad_ = controllers::deg_to_rad(scenario.robot.start_yaw_deg);
  const Eigen::Vector2d heading(std::cos(yaw_rad_), std::sin(yaw_rad_));
  axle_m_ = scenario.robot.start_position_m + footprint_.turn_centre_x_m * heading;
  touching_ = world_.overlaps(body_outline());
}

void KinematicEngine::set_wheel_targets(const controllers::WheelSpeeds& targets) {
  const double limit = description_.max_wheel_speed_radps;
  const controllers::WheelSpeeds clamped{std::clamp(targets.left_radps, -limit, limit),
                                         std::clamp(targets.right_radps, -limit, limit)};
  command_ = controllers::command_from(clamped, drive_geometry());
}

void KinematicEngine::step() {
  const double dt = 1.0 / physics_hz_;
  const double v = command_.v_mps;
  const double w = command_.omega_radps;
  const double turn = w * dt;
  if (std::abs(turn) < 1e-9) {
    // The arc's chord, to second order in the turn.
    const double mid = yaw_rad_ + 0.5 * turn;
    axle_m_ += v * dt * Eigen::Vector2d(std::cos(mid), std::sin(mid));
  } else {
    const double radius = v / w;
    axle_m_ += radius * Eigen::Vector2d(std::sin(yaw_rad_ + turn) - std::sin(yaw_rad_),
                                        std::cos(yaw_rad_) - std::cos(yaw_rad_ + turn));
  }
  yaw_rad_ = std::remainder(yaw_rad_ + turn, 2.0 * std::numbers::pi);
  ++steps_;
  touching_ = world_.overlaps(body_outline());
}

void KinematicEngine::sense(controllers::RangeScan& scan) {
  const Eigen::Isometry3d X = chassis_transform();
  const Eigen::Vector3d origin_W = X * sensor_.mount_position_m;
  begin_scan(sensor_, time_s(), ray_angles_rad_.size(), scan);
  const double mount_yaw_rad = scan.mount_yaw_rad;
  for (std::size_t i = 0; i < ray_angles_rad_.size(); ++i) {
    const double angle_R = mount_yaw_rad + ray_angles_rad_[i];
    const double angle_W = yaw_rad_ + angle_R;
    double range =
        world_.cast(origin_W.head<2>(), {std::cos(angle_W), std::sin(angle_W)}, origin_W.z(), sensor_.max_range_m);
    if (range < sensor_.max_range_m) range = std::max(range, sensor_.min_range_m);
    scan.angle_rad[i] = angle_R;
    scan.range_m[i] = noise_.apply(range);
  }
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

std::vector<Eigen::Vector2d> KinematicEngine::body_outline() const {
  const controllers::Pose2 p = pose();
  const Eigen::Vector2d h(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
  const Eigen::Vector2d n(-h.y(), h.x());
  const Eigen::Vector2d c = p.position_m();
  const double f = footprint_.front_m, b = footprint_.back_m, s = footprint_.half_width_m;
  return {c + f * h - s * n, c + f * h + s * n, c - b * h + s * n, c - b * h - s * n};
}

}  // namespace protean::sim
