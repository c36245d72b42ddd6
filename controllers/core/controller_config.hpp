#pragma once
// Which avoider drives the robot and how hard it may drive: the decision side's settings.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace protean::controllers {

struct TangentBugConfig {
  double clearance_m = 0.30;     ///< keep this far from sensed obstacles (m): robot radius 0.21 + margin
  double follow_gain = 2.0;      ///< heading correction per metre of following-distance error (rad/m)
  double leave_margin_m = 0.02;  ///< leave following when d_reach < d_followed - margin (m)
};

struct BugConfig {
  double clearance_m = 0.30;  ///< distance kept while following a boundary (m)
  double follow_gain = 2.0;   ///< heading correction per metre of following-distance error (rad/m)
};

struct ControllerConfig {
  std::string avoider = "tangent_bug";  ///< registry name (built-in or from a --plugin)
  std::int64_t rate_hz = 20;            ///< control rate; must divide the physics rate (Hz)
  double cruise_speed_mps = 0.25;       ///< the paper's constant speed (m/s)
  double max_yaw_rate_degps = 90.0;     ///< turn aggressiveness (deg/s)
  double max_accel_mps2 = 0.5;          ///< forward acceleration limit (m/s^2)
  double max_yaw_accel_degps2 = 360.0;  ///< yaw acceleration limit (deg/s^2)
  double heading_gain = 2.0;            ///< yaw rate per rad of heading error (1/s)
  TangentBugConfig tangent_bug;
  BugConfig bug;  ///< shared by bug0 and bug2
  /// The sensor-filter chain, in order, by registered name, between the workspace fence and
  /// the strategy (the paper's FTOs are the `fto` strategy; `fto_injector` places them in
  /// the chain instead, under strategy `none`).
  std::vector<std::string> filters;
  std::map<std::string, double> params;  ///< free parameters handed to plugin avoiders/filters
};

}  // namespace protean::controllers
