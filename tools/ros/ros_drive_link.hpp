#pragma once
// protean's robot over ROS 1 (`protean ros`, docs/ros.md): a run whose avoider is
// whatever node publishes /cmd_vel. The run publishes what the robot senses and where it
// is, on the simulated clock:
//
//   /clock         rosgraph_msgs/Clock     each sensor and control tick
//   /scan          sensor_msgs/LaserScan   each scan of the real world
//   /odom, /tf     the chassis pose and velocity (odom -> the URDF's root link)
//   /scan_fto      sensor_msgs/LaserScan   what the avoider would see: the scan with the
//                                          fence and the FTOs in it (each control tick)
//   /protean/goal  geometry_msgs/PointStamped  the waypoint to head for (each control tick)
//
// and takes the command from /cmd_vel (geometry_msgs/Twist: linear.x, angular.z). In
// lock-step each control tick waits for one /cmd_vel after its /scan_fto; in real time
// the run is paced to the wall clock and takes the latest command.

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "controllers/core/avoider.hpp"
#include "sim/run/simulation.hpp"
#include "tools/ros/ros_message_types.hpp"

namespace protean::ros_bridge {

struct DriveLinkOptions {
  bool lockstep = true;
  double command_timeout_s = 10.0;  ///< lock-step: wall time to wait for each /cmd_vel
};

class DriveLink {
 public:
  explicit DriveLink(const DriveLinkOptions& options);

  /// Waits (wall time) until a node subscribes to /scan_fto and one publishes /cmd_vel;
  /// false when none did within `timeout_s`.
  bool wait_for_controller(double timeout_s);

  /// After each real scan (RunOptions::on_scan): /clock, /odom, /tf and /scan.
  void scanned(const sim::Simulation& sim, double t_s);

  /// The avoider's tick: /clock, /protean/goal and /scan_fto, then the command (in
  /// lock-step the next /cmd_vel; empty when none came in time).
  std::optional<controllers::DriveCommand> decide(const controllers::RangeScan& sensed, const Eigen::Vector2d& goal_m,
                                                  double t_s);

  std::int64_t commands_received() const;
  double command_timeout_s() const { return options_.command_timeout_s; }

 private:
  void publish_clock(double t_s);
  void on_cmd_vel(const boost::shared_ptr<const msg::Twist>& twist);

  DriveLinkOptions options_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  static constexpr const char* kLaserFrame = "laser";
  ros::Publisher clock_, scan_, scan_fto_, odom_, tf_, tf_static_, goal_;
  ros::Subscriber cmd_vel_;
  mutable std::mutex mutex_;
  controllers::DriveCommand latest_;
  std::int64_t received_ = 0;
  std::optional<double> clock_s_;  ///< the last /clock published
  bool frames_known_ = false;      ///< the robot's frames, read from the run at its first scan
  std::string base_frame_;
  double stand_height_m_ = 0.0;
  double scan_period_s_ = 0.05;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
};

/// The avoider `protean ros` runs: the command from the link's /cmd_vel.
class CmdVelAvoider final : public controllers::Avoider {
 public:
  explicit CmdVelAvoider(DriveLink& link) : link_(link) {}
  controllers::DriveCommand step(const controllers::Pose2& pose, const controllers::RangeScan& scan,
                                 const Eigen::Vector2d& goal_m, double t_s) override;
  std::string_view mode() const override { return "ros"; }
  std::optional<std::string> failure() const override { return failure_; }

 private:
  DriveLink& link_;
  std::optional<std::string> failure_;
};

}  // namespace protean::ros_bridge
