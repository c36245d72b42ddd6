#pragma once
// protean's values as ROS 1 messages (Debian's message packages): the conventions of
// REP 103 (SI units, x forward, y left, z up) and REP 117 (a ray with no return reads
// +inf), stamps on the simulated clock (t = 0 at the run's start).

#include <ros/time.h>

#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "controllers/core/types.hpp"
#include "tools/ros/ros_message_types.hpp"

namespace protean::ros_bridge {

/// The simulated time `t_s` as a stamp (t = 0 is ros::Time(0)).
ros::Time sim_stamp(double t_s);
/// The same as a bag's record time, which rosbag needs at ros::TIME_MIN or later.
ros::Time bag_time(double t_s);

msg::Quaternion yaw_quaternion(double yaw_rad);
msg::TransformStamped to_transform(const Eigen::Isometry3d& X_parent_child, const std::string& parent,
                                   const std::string& child, double t_s);

/// Why a RangeScan cannot be a LaserScan: its rays are not evenly spaced.
class ScanLayoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `scan` in the sensor's own frame `frame_id` (its rays turned by -mount_yaw_rad): the
/// rays must be evenly spaced (protean's are). A miss (range_m == max_range_m) reads
/// +inf; every other range is the float nearest the double. `period_s` is the time
/// between scans (scan_time).
msg::LaserScan to_laser_scan(const controllers::RangeScan& scan, double t_s, const std::string& frame_id,
                             double period_s);

/// The chassis pose and body velocity of a trajectory row: the pose in `odom_frame` at
/// height `z_m`, the twist in `child_frame` (forward, lateral, yaw rate).
msg::Odometry to_odometry(const controllers::Pose2& pose, double z_m, double forward_mps, double lateral_mps,
                          double omega_radps, double t_s, const std::string& odom_frame,
                          const std::string& child_frame);

}  // namespace protean::ros_bridge
