#pragma once
// The paper's method on a real robot: a LaserScan filter that injects protean's FTOs
// into each scan, between the laser driver and the planner. It holds protean's own FTO
// injector (source, schedule, placement and dodge-fit rules) configured from a protean
// scenario (its fto section, the workspace the dodges keep inside, the sensor's mount
// and the controller's cruise speed and clearance), and the robot's recent poses. Plain
// C++ over the ROS message types: the node (fto_filter_node.cpp) feeds it.
//
// Each scan is checked before it is used, and refused with a reason (the node logs it)
// rather than half-used: no rays, angles that do not describe its rays, intensities of
// another count, range limits that are not limits, a stamp not after the last scan's, no
// pose at its stamp. The clock of the FTO schedule starts at the first scan accepted.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "controllers/fto/fto_injector.hpp"
#include "controllers/mission/patrol_mission.hpp"
#include "sim/scenario/scenario.hpp"
#include "tools/ros/ros_message_types.hpp"

namespace protean::ros_bridge {

class ScanFtoFilter {
 public:
  /// `max_pose_gap_s`: a scan newer than the newest pose by more than this is refused
  /// (one within it is taken at the newest pose); poses are interpolated between the two
  /// about a scan's stamp.
  explicit ScanFtoFilter(const sim::Scenario& scenario, double max_pose_gap_s = 0.1);
  ~ScanFtoFilter();

  /// A pose of the robot's base (the odom child frame) at `stamp_s`; one not after the
  /// newest is refused (returns the reason).
  std::optional<std::string> add_pose(double stamp_s, const controllers::Pose2& pose);

  struct Result {
    std::optional<msg::LaserScan> scan;  ///< the scan with the FTOs in it
    std::string refusal;                 ///< why there is none
    std::optional<std::int64_t> fto;     ///< the active FTO's index, if any
  };
  /// The scan with the FTOs injected: rays the FTO is nearer on read its range, every
  /// other ray is the input's, bit for bit (NaN and inf included).
  Result filter(const msg::LaserScan& scan);

  std::int64_t scans_filtered() const { return filtered_; }

 private:
  std::optional<controllers::Pose2> pose_at(double stamp_s) const;

  sim::Scenario scenario_;
  double max_pose_gap_s_;
  std::unique_ptr<controllers::FtoInjector> injector_;
  std::unique_ptr<controllers::PatrolMission> mission_;  ///< the goal, for ftos' "in the way"
  std::deque<std::pair<double, controllers::Pose2>> poses_;
  std::optional<double> start_s_;  ///< the stamp of the first scan accepted
  std::optional<double> last_scan_s_;
  std::int64_t filtered_ = 0;
  controllers::RangeScan work_;
};

}  // namespace protean::ros_bridge
