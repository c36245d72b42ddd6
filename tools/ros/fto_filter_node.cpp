// protean_fto_filter: the paper's FTOs as a ROS 1 node between a laser driver and a
// planner (docs/ros.md). It subscribes to `scan` (sensor_msgs/LaserScan) and `odom`
// (nav_msgs/Odometry: the base's pose, in any fixed frame) and publishes `scan_fto`, the
// scan with protean's FTOs injected. Private parameters:
//   ~scenario  a protean scenario file or shipped world name (default paper_empty): its
//              fto section, workspace, sensor mount, controller and mission
//   ~fto/KEY   any key of the fto section, overriding the scenario's (same names, e.g.
//              ~fto/t_s_range_s: [2, 20], ~fto/source: keyed)
//   ~max_pose_gap_s  how much older than a scan the newest pose may be (default 0.1)
// Every scan refused, and why, is logged (at most once a second for each reason); none
// is published half-made.
#include <ros/ros.h>

#include <map>
#include <string>
#include <vector>

#include "sim/scenario/data_paths.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/scenario_error.hpp"
#include "tools/ros/scan_fto_filter.hpp"

namespace {
using protean::ros_bridge::ScanFtoFilter;
namespace msg = protean::ros_bridge::msg;

/// A parameter's value as the scenario format writes it (YAML flow style).
std::string yaml_of(XmlRpc::XmlRpcValue& value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(value) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(value));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char text[64];
      std::snprintf(text, sizeof text, "%.17g", static_cast<double>(value));
      return text;
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(value);
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::string text = "[";
      for (int i = 0; i < value.size(); ++i) text += (i ? ", " : "") + yaml_of(value[i]);
      return text + "]";
    }
    default:
      return "~";
  }
}

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "protean_fto_filter");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  std::string scenario_name = "paper_empty";
  private_nh.getParam("scenario", scenario_name);
  std::vector<std::string> overrides;
  XmlRpc::XmlRpcValue fto;
  if (private_nh.getParam("fto", fto) && fto.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto& [key, value] : fto) overrides.push_back("fto." + key + "=" + yaml_of(value));
  }
  double max_pose_gap_s = 0.1;
  private_nh.getParam("max_pose_gap_s", max_pose_gap_s);

  std::unique_ptr<ScanFtoFilter> filter;
  try {
    const auto path = protean::sim::scenario::resolve_scenario_path(scenario_name);
    filter =
        std::make_unique<ScanFtoFilter>(protean::sim::scenario::load_scenario_file(path, overrides), max_pose_gap_s);
    ROS_INFO("protean_fto_filter: FTOs of %s (%zu fto parameters over it)", path.string().c_str(), overrides.size());
  } catch (const std::exception& e) {
    ROS_FATAL("protean_fto_filter: ~scenario %s: %s", scenario_name.c_str(), e.what());
    return 2;
  }

  ros::Publisher out = nh.advertise<msg::LaserScan>("scan_fto", 10);
  // Each kind of refusal (its first three words) is logged at most once a second.
  std::map<std::string, ros::WallTime> last_said;
  auto warn = [&last_said](const std::string& why) {
    std::size_t end = 0;
    for (int words = 0; words < 3 && end != std::string::npos; ++words) end = why.find(' ', end + 1);
    const std::string kind = why.substr(0, end);
    const ros::WallTime now = ros::WallTime::now();
    const auto it = last_said.find(kind);
    if (it != last_said.end() && (now - it->second).toSec() < 1.0) return;
    last_said[kind] = now;
    ROS_WARN("protean_fto_filter: %s", why.c_str());
  };
  ros::Subscriber odom = nh.subscribe<
      msg::Odometry>("odom", 100, [&filter, &warn](const boost::shared_ptr<const msg::Odometry>& m) {
    const auto& p = m->pose.pose;
    if (const auto why = filter->add_pose(m->header.stamp.toSec(), {p.position.x, p.position.y, yaw_of(p.orientation)}))
      warn("odom refused: " + *why);
  });
  std::optional<std::int64_t> shown;
  ros::Subscriber scan = nh.subscribe<msg::LaserScan>(
      "scan", 10, [&filter, &out, &warn, &shown](const boost::shared_ptr<const msg::LaserScan>& m) {
        ScanFtoFilter::Result result = filter->filter(*m);
        if (!result.scan) {
          warn(result.refusal);
          return;
        }
        if (result.fto != shown) {
          if (result.fto) ROS_INFO("protean_fto_filter: FTO %lld appears", static_cast<long long>(*result.fto));
          shown = result.fto;
        }
        out.publish(*result.scan);
      });
  ros::spin();
  return 0;
}
