#pragma once
// A captured run (run_capture.hpp) as a ROS 1 bag, written with Debian's rosbag_storage:
//
//   /scan               sensor_msgs/LaserScan   each scan of the real world (sensor rate)
//   /scan_fto           sensor_msgs/LaserScan   what the avoider saw: the same scan with the
//                                               fence and the FTOs in it (control rate)
//   /odom               nav_msgs/Odometry       each trajectory.csv row (output rate)
//   /tf                 tf2_msgs/TFMessage      map -> odom (identity), odom -> the URDF's
//                                               root, root -> the driven wheels, at each row
//                                               (and at t = 0, from the start pose)
//   /tf_static          tf2_msgs/TFMessage      the URDF's other joints (fixed, or at zero)
//                                               and the root -> laser mount, latched
//   /joint_states       sensor_msgs/JointState  the driven wheels at each row
//   /cmd_vel            geometry_msgs/Twist     the command at each control tick
//   /protean/ftos       visualization_msgs/MarkerArray   the FTOs active, at each change
//   /protean/world      visualization_msgs/MarkerArray   obstacles, border, contour and
//                                               cross-section, latched
//   /robot_description  std_msgs/String         the URDF, latched
//
// Stamps are simulated time. docs/ros.md says how to open the bag.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tools/ros/run_capture.hpp"

namespace protean::ros_bridge {

/// Messages written per topic.
using TopicCounts = std::map<std::string, std::int64_t>;

/// Writes `run` as a bag at `bag_file`: first to a sibling `.partial` file, renamed into
/// place once closed, so that a failure leaves no bag. Throws std::runtime_error (the
/// file named) when it cannot.
TopicCounts write_bag(const CapturedRun& run, const std::filesystem::path& bag_file);

/// A team's runs in one bag: robot k's topics under /robotK (/robotK/scan, ...) and its
/// frames under robotK/ (map -> robotK/odom -> robotK/base_link); /tf, /tf_static and
/// /protean/world shared.
TopicCounts write_bag(const std::vector<const CapturedRun*>& robots, const std::filesystem::path& bag_file);

}  // namespace protean::ros_bridge
