#pragma once
// The ROS 1 messages protean writes, as C++20 can compile them. Debian's generated
// message headers name ContainerAllocator::rebind, which C++20 took out of
// std::allocator, so the messages' usual typedefs (sensor_msgs::LaserScan, ...) do not
// compile here; the same message templates over RosAllocator, which has rebind, do. The
// type names, md5sums and bytes on the wire are the same: only the C++ containers differ.

#include <geometry_msgs/Point.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/ColorRGBA.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <string>

#include <tf2_msgs/TFMessage.h>

namespace protean::ros_bridge {

template <typename T>
struct RosAllocator : std::allocator<T> {
  using value_type = T;
  template <typename U>
  struct rebind {
    using other = RosAllocator<U>;
  };
  RosAllocator() noexcept = default;
  template <typename U>
  RosAllocator(const RosAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor): allocators convert
};
template <typename T, typename U>
bool operator==(const RosAllocator<T>&, const RosAllocator<U>&) {
  return true;
}

namespace msg {
using Alloc = RosAllocator<void>;
using Point = geometry_msgs::Point_<Alloc>;
using PointStamped = geometry_msgs::PointStamped_<Alloc>;
using Clock = rosgraph_msgs::Clock_<Alloc>;
using Quaternion = geometry_msgs::Quaternion_<Alloc>;
using TransformStamped = geometry_msgs::TransformStamped_<Alloc>;
using Twist = geometry_msgs::Twist_<Alloc>;
using Odometry = nav_msgs::Odometry_<Alloc>;
using JointState = sensor_msgs::JointState_<Alloc>;
using LaserScan = sensor_msgs::LaserScan_<Alloc>;
using ColorRGBA = std_msgs::ColorRGBA_<Alloc>;
using String = std_msgs::String_<Alloc>;
using TFMessage = tf2_msgs::TFMessage_<Alloc>;
using Marker = visualization_msgs::Marker_<Alloc>;
using MarkerArray = visualization_msgs::MarkerArray_<Alloc>;
/// A message's string field.
using Text = std::basic_string<char, std::char_traits<char>, RosAllocator<char>>;
inline Text text(const std::string& s) { return Text(s.begin(), s.end()); }
}  // namespace msg

}  // namespace protean::ros_bridge
