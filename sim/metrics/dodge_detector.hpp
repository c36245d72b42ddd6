#pragma once
// How an adversary who knows the method sees FTOs without seeing them: from the robot's
// trajectory alone. A robot that knows no obstacle drives straight at its waypoint; an
// FTO makes it turn away and, once gone, back. The detector watches the direction of
// motion over the last `window` samples against the bearing to the mission's goal (the
// adversary knows the patrol's waypoints and their order):
// * a dodge starts at the first sample at which the deviation exceeds `onset_deg`, after
//   at least `steady_s` in which it stayed below `end_deg`, with the robot at least
//   `clear_m` from both the waypoint it left and its goal (turns at the waypoints are not
//   dodges);
// * it ends at the first later sample at which the deviation is back below `end_deg`.
// Samples slower than `min_speed_mps` (turning in place) or within `clear_m` of the goal
// count as neither steady nor deviating.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

struct DodgeDetectorSettings {
  std::vector<Eigen::Vector2d> waypoints_m;
  double dt_s = 0.05;
  int window = 5;
  double onset_deg = 20.0;
  double end_deg = 10.0;
  double steady_s = 1.0;
  double clear_m = 0.5;
  double min_speed_mps = 0.1;
};

/// A dodge as the trajectory shows it: when the deviation started and ended (s).
struct Dodge {
  double onset_s = 0.0;
  double end_s = 0.0;
  Eigen::Vector2d end_position_m{0.0, 0.0};  ///< where the robot was when it ended
  std::size_t end_goal = 0;                  ///< and the waypoint it was heading for
};

class DodgeDetector {
 public:
  explicit DodgeDetector(DodgeDetectorSettings settings);
  /// The next sample: time, chassis position, and the mission's goal waypoint.
  void observe(double t_s, const Eigen::Vector2d& position_m, std::size_t goal_index);
  const std::vector<Dodge>& dodges() const { return dodges_; }

 private:
  DodgeDetectorSettings settings_;
  std::vector<Eigen::Vector2d> ring_;
  std::int64_t n_ = 0;
  std::optional<double> steady_since_s_;
  std::optional<double> onset_s_;
  std::vector<Dodge> dodges_;
};

}  // namespace protean::sim::metrics
