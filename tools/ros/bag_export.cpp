#include "tools/ros/bag_export.hpp"

#include <rosbag/bag.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <stdexcept>

#include <boost/make_shared.hpp>

#include "tools/ros/ros_messages.hpp"
#include "tools/ros/world_markers.hpp"

namespace protean::ros_bridge {

namespace fs = std::filesystem;

namespace {
constexpr const char* kMapFrame = "map";
constexpr const char* kOdomFrame = "odom";

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).toRotationMatrix();
  return X;
}

/// The URDF's joints as tf sees them: the driven wheels move, every other joint stands
/// at its origin (protean locks them, or lets a caster ball roll unrecorded).
struct RobotFrames {
  std::string root;
  std::string laser;
  struct Wheel {
    std::string joint, parent, child;
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
    double forward_sign = 1.0;  ///< +1 when turning about the axis by + rolls the robot forward
  };
  Wheel left, right;
  std::vector<msg::TransformStamped> fixed;
};

/// `prefix` is put before every frame name (a team's "robotK/"; nothing for one robot).
RobotFrames robot_frames(const CapturedRun& run, const std::string& prefix) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(run.urdf_xml);
  if (!model || !model->getRoot())
    throw std::runtime_error("the robot's URDF does not parse: " + run.scenario.robot.urdf_file);
  RobotFrames frames;
  frames.root = prefix + model->getRoot()->name;
  frames.laser = prefix + (model->links_.count("laser") ? "protean_laser" : "laser");
  const std::string& left_joint = run.robot.links.at(static_cast<std::size_t>(run.robot.left_wheel)).joint_name;
  const std::string& right_joint = run.robot.links.at(static_cast<std::size_t>(run.robot.right_wheel)).joint_name;
  for (const auto& [name, joint] : model->joints_) {
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (name == left_joint || name == right_joint) {
      RobotFrames::Wheel& wheel = name == left_joint ? frames.left : frames.right;
      wheel.joint = name;
      wheel.parent = prefix + joint->parent_link_name;
      wheel.child = prefix + joint->child_link_name;
      wheel.origin = origin;
      wheel.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
      // Rolling forward (+x) is a turn about the robot's left (+y) axis.
      wheel.forward_sign = (origin.linear() * wheel.axis).y() >= 0.0 ? 1.0 : -1.0;
      continue;
    }
    frames.fixed.push_back(
        to_transform(origin, prefix + joint->parent_link_name, prefix + joint->child_link_name, 0.0));
  }
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = run.scenario.sensor.mount_position_m;
  mount.linear() =
      Eigen::AngleAxisd(run.scenario.sensor.mount_yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  frames.fixed.push_back(to_transform(mount, frames.root, frames.laser, 0.0));
  return frames;
}

/// A latched topic's connection header (rosbag play republishes it to late subscribers).
template <typename M>
boost::shared_ptr<ros::M_string> latched_header(const M& msg) {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype(msg);
  (*header)["md5sum"] = ros::message_traits::md5sum(msg);
  (*header)["message_definition"] = ros::message_traits::definition(msg);
  (*header)["callerid"] = "/protean_export";
  (*header)["latching"] = "1";
  return header;
}

/// A trajectory.csv column by name (NaN where the engine has no value).
const std::vector<double>& column(const sim::TrajectoryTable& rows, const std::string& name) {
  const auto it = std::find(rows.names.begin(), rows.names.end(), name);
  if (it == rows.names.end()) throw std::runtime_error("trajectory.csv has no column " + name);
  return rows.numbers.at(static_cast<std::size_t>(it - rows.names.begin()));
}

/// Something to write at a time; ties keep the order they were added in.
struct Event {
  double t_s;
  int order;
  std::function<void()> write;
};
}  // namespace

TopicCounts write_bag(const CapturedRun& run, const fs::path& bag_file) {
  return write_bag(std::vector{&run}, bag_file);
}

TopicCounts write_bag(const std::vector<const CapturedRun*>& robots, const fs::path& bag_file) {
  if (robots.empty()) throw std::runtime_error("writing " + bag_file.string() + ": no robot to write");
  const fs::path partial = fs::path(bag_file.string() + ".partial");
  TopicCounts counts;
  const bool team = robots.size() > 1;

  rosbag::Bag bag;
  try {
    bag.open(partial.string(), rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    std::vector<Event> events;
    auto add = [&events](double t_s, std::function<void()> write) {
      events.push_back({t_s, static_cast<int>(events.size()), std::move(write)});
    };
    auto write = [&bag, &counts](const std::string& topic, double t_s, const auto& msg,
                                 boost::shared_ptr<ros::M_string> header = {}) {
      bag.write(topic, bag_time(t_s), msg, header);
      ++counts[topic];
    };
    // A team's robot k under /robotK (topics) and robotK/ (frames); one robot as it is.
    std::vector<RobotFrames> all_frames;
    for (std::size_t k = 0; k < robots.size(); ++k)
      all_frames.push_back(robot_frames(*robots[k], team ? "robot" + std::to_string(k) + "/" : ""));

    // Latched at the start: the URDFs, the static frames of every robot and the world.
    add(0.0, [&] {
      msg::TFMessage statics;
      for (std::size_t k = 0; k < robots.size(); ++k) {
        msg::String urdf;
        urdf.data = msg::text(robots[k]->urdf_xml);
        write((team ? "/robot" + std::to_string(k) : std::string()) + "/robot_description", 0.0, urdf,
              latched_header(urdf));
        statics.transforms.insert(statics.transforms.end(), all_frames[k].fixed.begin(), all_frames[k].fixed.end());
      }
      write("/tf_static", 0.0, statics, latched_header(statics));
      const msg::MarkerArray world = world_markers(robots.front()->scenario, kMapFrame);
      write("/protean/world", 0.0, world, latched_header(world));
    });

    // Each robot's messages. The events run after this loop: what they use lives in
    // `robot_state` (a deque: its elements stay put) or is copied into them.
    struct RobotState {
      const CapturedRun* run;
      const RobotFrames* frames;
      std::string ns, odom_frame;
      double scan_period_s, z_m;
      std::function<void(double, const controllers::Pose2&, double, double)> tf_at;
    };
    std::deque<RobotState> robot_state;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const std::string prefix = team ? "robot" + std::to_string(k) : "";
      RobotState& c = robot_state.emplace_back(RobotState{robots[k],
                                                          &all_frames[k],
                                                          team ? "/" + prefix : "",
                                                          (team ? prefix + "/" : "") + kOdomFrame,
                                                          1.0 / static_cast<double>(robots[k]->scenario.sensor.rate_hz),
                                                          robots[k]->stand_height_m,
                                                          {}});
      const CapturedRun& run = *c.run;
      // The robot's frames at a pose, the wheels at their angles.
      c.tf_at = [&c, &write](double t_s, const controllers::Pose2& pose, double left_rad, double right_rad) {
        const RobotFrames& frames = *c.frames;
        msg::TFMessage tf;
        tf.transforms.push_back(to_transform(Eigen::Isometry3d::Identity(), kMapFrame, c.odom_frame, t_s));
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, c.z_m);
        X.linear() = Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        tf.transforms.push_back(to_transform(X, c.odom_frame, frames.root, t_s));
        for (const auto& [wheel, angle] : {std::pair{&frames.left, left_rad}, std::pair{&frames.right, right_rad}}) {
          const Eigen::Isometry3d turned = wheel->origin * Eigen::AngleAxisd(wheel->forward_sign * angle, wheel->axis);
          tf.transforms.push_back(to_transform(turned, wheel->parent, wheel->child, t_s));
        }
        write("/tf", t_s, tf);
      };
      if (!run.scans.empty() && run.scans.front().t_s == 0.0)
        add(0.0, [&c] { c.tf_at(0.0, c.run->scans.front().pose, 0.0, 0.0); });

      // The trajectory rows: odom, tf, joint states. Wheel angles are the wheel speeds
      // integrated by the trapezoid rule from zero at t = 0 (speeds from the body's velocity
      // on the kinematic engine, which has no wheels).
      const auto& t = column(run.rows, "t_s");
      const auto& x = column(run.rows, "x_m");
      const auto& y = column(run.rows, "y_m");
      const auto& yaw = column(run.rows, "yaw_rad");
      const auto& forward = column(run.rows, "v_forward_mps");
      const auto& lateral = column(run.rows, "v_lateral_mps");
      const auto& omega = column(run.rows, "omega_radps");
      const auto& left_speed = column(run.rows, "left_speed_radps");
      const auto& right_speed = column(run.rows, "right_speed_radps");
      const double r = run.robot.wheel_radius_m, half_track = 0.5 * run.robot.track_width_m;
      double left_rad = 0.0, right_rad = 0.0, last_t = 0.0, last_left = 0.0, last_right = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        const double wl = std::isnan(left_speed[i]) ? (forward[i] - omega[i] * half_track) / r : left_speed[i];
        const double wr = std::isnan(right_speed[i]) ? (forward[i] + omega[i] * half_track) / r : right_speed[i];
        left_rad += 0.5 * (wl + last_left) * (t[i] - last_t);
        right_rad += 0.5 * (wr + last_right) * (t[i] - last_t);
        last_t = t[i];
        last_left = wl;
        last_right = wr;
        const controllers::Pose2 pose{x[i], y[i], yaw[i]};
        const double ti = t[i], v = forward[i], lat = lateral[i], w = omega[i];
        add(ti, [&c, &write, ti, pose, v, lat, w, wl, wr, left_rad, right_rad] {
          const RobotFrames& frames = *c.frames;
          write(c.ns + "/odom", ti, to_odometry(pose, c.z_m, v, lat, w, ti, c.odom_frame, frames.root));
          c.tf_at(ti, pose, left_rad, right_rad);
          msg::JointState joints;
          joints.header.stamp = sim_stamp(ti);
          joints.name.push_back(msg::text(frames.left.joint));
          joints.name.push_back(msg::text(frames.right.joint));
          joints.position.push_back(frames.left.forward_sign * left_rad);
          joints.position.push_back(frames.right.forward_sign * right_rad);
          joints.velocity.push_back(frames.left.forward_sign * wl);
          joints.velocity.push_back(frames.right.forward_sign * wr);
          write(c.ns + "/joint_states", ti, joints);
        });
      }

      for (const CapturedScan& scan : run.scans) {
        add(scan.t_s, [&c, &write, &scan] {
          write(c.ns + "/scan", scan.t_s, to_laser_scan(scan.scan, scan.t_s, c.frames->laser, c.scan_period_s));
        });
      }

      // The avoider's view and the command at each control tick; the FTO markers when the
      // set of active FTOs changes (an empty set first, so that a viewer starts clean).
      std::optional<std::vector<std::int64_t>> shown;
      for (const CapturedDecision& decision : run.decisions) {
        const bool changed = !shown || *shown != decision.active_ftos;
        if (changed) shown = decision.active_ftos;
        add(decision.t_s, [&c, &write, &decision, changed] {
          const double ti = decision.t_s;
          write(c.ns + "/scan_fto", ti, to_laser_scan(decision.sensed, ti, c.frames->laser, c.scan_period_s));
          msg::Twist cmd;
          cmd.linear.x = decision.command.v_mps;
          cmd.angular.z = decision.command.omega_radps;
          write(c.ns + "/cmd_vel", ti, cmd);
          if (!changed) return;
          std::vector<const controllers::FtoRecord*> active;
          for (const std::int64_t index : decision.active_ftos) {
            for (const auto& fto : c.run->ftos)
              if (fto.index == index) active.push_back(&fto);
          }
          write(c.ns + "/protean/ftos", ti,
                fto_markers(active, ti, c.run->scenario.sensor.mount_position_m.z(), kMapFrame));
        });
      }
    }

    std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
      return a.t_s < b.t_s || (a.t_s == b.t_s && a.order < b.order);
    });
    for (const Event& event : events) event.write();
    bag.close();
  } catch (const std::exception& e) {
    bag.close();
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw std::runtime_error("writing " + bag_file.string() + " failed: " + e.what());
  }
  std::error_code ec;
  fs::rename(partial, bag_file, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw std::runtime_error("cannot put the bag at " + bag_file.string() + ": " + ec.message());
  }
  return counts;
}

}  // namespace protean::ros_bridge
