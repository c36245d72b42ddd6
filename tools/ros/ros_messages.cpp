#include "tools/ros/ros_messages.hpp"

#include <cmath>
#include <limits>

namespace protean::ros_bridge {

ros::Time sim_stamp(double t_s) { return ros::Time(t_s); }

ros::Time bag_time(double t_s) {
  const ros::Time stamp = sim_stamp(t_s);
  return stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp;
}

msg::Quaternion yaw_quaternion(double yaw_rad) {
  msg::Quaternion q;
  q.x = 0.0;
  q.y = 0.0;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

msg::TransformStamped to_transform(const Eigen::Isometry3d& X_parent_child, const std::string& parent,
                                   const std::string& child, double t_s) {
  msg::TransformStamped tf;
  tf.header.stamp = sim_stamp(t_s);
  tf.header.frame_id = msg::text(parent);
  tf.child_frame_id = msg::text(child);
  const Eigen::Vector3d p = X_parent_child.translation();
  const Eigen::Quaterniond q(X_parent_child.rotation());
  tf.transform.translation.x = p.x();
  tf.transform.translation.y = p.y();
  tf.transform.translation.z = p.z();
  tf.transform.rotation.x = q.x();
  tf.transform.rotation.y = q.y();
  tf.transform.rotation.z = q.z();
  tf.transform.rotation.w = q.w();
  return tf;
}

msg::LaserScan to_laser_scan(const controllers::RangeScan& scan, double t_s, const std::string& frame_id,
                             double period_s) {
  const std::size_t n = scan.range_m.size();
  if (n == 0 || scan.angle_rad.size() != n)
    throw ScanLayoutError("a scan with no rays, or angles and ranges of different counts");
  const double increment = n > 1 ? (scan.angle_rad[n - 1] - scan.angle_rad[0]) / static_cast<double>(n - 1) : 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double expected = scan.angle_rad[0] + increment * static_cast<double>(i);
    if (std::abs(scan.angle_rad[i] - expected) > 1e-9)
      throw ScanLayoutError("ray " + std::to_string(i) + " is not evenly spaced from the first");
  }
  msg::LaserScan msg;
  msg.header.stamp = sim_stamp(t_s);
  msg.header.frame_id = msg::text(frame_id);
  msg.angle_min = static_cast<float>(scan.angle_rad[0] - scan.mount_yaw_rad);
  msg.angle_max = static_cast<float>(scan.angle_rad[n - 1] - scan.mount_yaw_rad);
  msg.angle_increment = static_cast<float>(increment);
  msg.time_increment = 0.0f;  // every ray of a scan is cast at the same instant
  msg.scan_time = static_cast<float>(period_s);
  msg.range_min = static_cast<float>(scan.min_range_m);
  msg.range_max = static_cast<float>(scan.max_range_m);
  msg.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    msg.ranges[i] = scan.hit(i) ? static_cast<float>(scan.range_m[i]) : std::numeric_limits<float>::infinity();
  return msg;
}

msg::Odometry to_odometry(const controllers::Pose2& pose, double z_m, double forward_mps, double lateral_mps,
                          double omega_radps, double t_s, const std::string& odom_frame,
                          const std::string& child_frame) {
  msg::Odometry odom;
  odom.header.stamp = sim_stamp(t_s);
  odom.header.frame_id = msg::text(odom_frame);
  odom.child_frame_id = msg::text(child_frame);
  odom.pose.pose.position.x = pose.x_m;
  odom.pose.pose.position.y = pose.y_m;
  odom.pose.pose.position.z = z_m;
  odom.pose.pose.orientation = yaw_quaternion(pose.yaw_rad);
  odom.twist.twist.linear.x = forward_mps;
  odom.twist.twist.linear.y = lateral_mps;
  odom.twist.twist.angular.z = omega_radps;
  return odom;
}

}  // namespace protean::ros_bridge
