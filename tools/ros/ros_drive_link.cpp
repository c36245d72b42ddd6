#include "tools/ros/ros_drive_link.hpp"

#include <thread>

#include "tools/ros/ros_messages.hpp"

namespace protean::ros_bridge {

DriveLink::DriveLink(const DriveLinkOptions& options) : options_(options) {
  nh_.setCallbackQueue(&queue_);
  // The run goes as fast as its controller answers, far faster than real time: deep
  // queues, so that a slower listener (a recorder, a viewer) loses no tick.
  constexpr std::uint32_t kQueue = 1000;
  clock_ = nh_.advertise<msg::Clock>("/clock", kQueue);
  scan_ = nh_.advertise<msg::LaserScan>("scan", kQueue);
  scan_fto_ = nh_.advertise<msg::LaserScan>("scan_fto", kQueue);
  odom_ = nh_.advertise<msg::Odometry>("odom", kQueue);
  tf_ = nh_.advertise<msg::TFMessage>("/tf", kQueue);
  tf_static_ = nh_.advertise<msg::TFMessage>("/tf_static", 1, true);
  goal_ = nh_.advertise<msg::PointStamped>("protean/goal", kQueue);
  cmd_vel_ = nh_.subscribe<msg::Twist>("cmd_vel", 10, &DriveLink::on_cmd_vel, this);
}

bool DriveLink::wait_for_controller(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (scan_fto_.getNumSubscribers() == 0 || cmd_vel_.getNumPublishers() == 0) {
    if (std::chrono::steady_clock::now() > until || !ros::ok()) return false;
    queue_.callAvailable(ros::WallDuration(0.05));
  }
  wall_start_ = std::chrono::steady_clock::now();
  return true;
}

void DriveLink::on_cmd_vel(const boost::shared_ptr<const msg::Twist>& twist) {
  const std::lock_guard lock(mutex_);
  latest_ = {twist->linear.x, twist->angular.z};
  ++received_;
}

std::int64_t DriveLink::commands_received() const {
  const std::lock_guard lock(mutex_);
  return received_;
}

void DriveLink::publish_clock(double t_s) {
  if (clock_s_ && *clock_s_ >= t_s) return;
  clock_s_ = t_s;
  msg::Clock clock;
  clock.clock = sim_stamp(t_s);
  clock_.publish(clock);
}

void DriveLink::scanned(const sim::Simulation& sim, double t_s) {
  if (!frames_known_) {
    // The frames from the robot the run built: its root link, the laser on its mount.
    const sim::RobotDescription& robot = sim.engine().description();
    base_frame_ = robot.links.front().name;
    stand_height_m_ = -sim::lowest_point_z(robot);
    scan_period_s_ = 1.0 / static_cast<double>(sim.scenario().sensor.rate_hz);
    Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
    mount.translation() = sim.scenario().sensor.mount_position_m;
    mount.linear() = Eigen::AngleAxisd(sim.scenario().sensor.mount_yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ())
                         .toRotationMatrix();
    msg::TFMessage statics;
    statics.transforms.push_back(to_transform(mount, base_frame_, kLaserFrame, 0.0));
    tf_static_.publish(statics);
    frames_known_ = true;
  }
  publish_clock(t_s);
  const controllers::Pose2 pose = sim.engine().pose();
  const sim::BodyVelocity velocity = sim.engine().body_velocity();
  odom_.publish(to_odometry(pose, stand_height_m_, velocity.forward_mps, velocity.lateral_mps, velocity.yaw_rate_radps,
                            t_s, "odom", base_frame_));
  msg::TFMessage tf;
  tf.transforms.push_back(to_transform(Eigen::Isometry3d::Identity(), "map", "odom", t_s));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, stand_height_m_);
  X.linear() = Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.transforms.push_back(to_transform(X, "odom", base_frame_, t_s));
  tf_.publish(tf);
  scan_.publish(to_laser_scan(sim.real_scan(), t_s, kLaserFrame, scan_period_s_));
}

std::optional<controllers::DriveCommand> DriveLink::decide(const controllers::RangeScan& sensed,
                                                           const Eigen::Vector2d& goal_m, double t_s) {
  if (!options_.lockstep) {
    // Real time: the simulated clock keeps to the wall clock.
    std::this_thread::sleep_until(wall_start_ + std::chrono::duration<double>(t_s));
  }
  const std::int64_t before = commands_received();
  publish_clock(t_s);
  msg::PointStamped goal;
  goal.header.stamp = sim_stamp(t_s);
  goal.header.frame_id = msg::text("map");
  goal.point.x = goal_m.x();
  goal.point.y = goal_m.y();
  goal_.publish(goal);
  scan_fto_.publish(to_laser_scan(sensed, t_s, kLaserFrame, scan_period_s_));
  if (!options_.lockstep) {
    queue_.callAvailable();
    const std::lock_guard lock(mutex_);
    return latest_;
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.command_timeout_s);
  while (commands_received() == before) {
    if (std::chrono::steady_clock::now() > until || !ros::ok()) return std::nullopt;
    queue_.callAvailable(ros::WallDuration(0.001));
  }
  const std::lock_guard lock(mutex_);
  return latest_;
}

controllers::DriveCommand CmdVelAvoider::step(const controllers::Pose2&, const controllers::RangeScan& scan,
                                              const Eigen::Vector2d& goal_m, double t_s) {
  const auto command = link_.decide(scan, goal_m, t_s);
  if (!command) {
    failure_ = "no /cmd_vel within " + std::to_string(link_.command_timeout_s()) +
               " s of /scan_fto at t = " + std::to_string(t_s) + " s (lock-step: one /cmd_vel for each /scan_fto)";
    return {};
  }
  return *command;
}

}  // namespace protean::ros_bridge
