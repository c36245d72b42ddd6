#pragma once
// What the controller asked for against what the robot did: the commanded (v, omega)
// integrated kinematically (a perfect unicycle) from the robot's real pose, restarted
// from the real pose every window; the distance between the two at the end of each
// window is a tracking error. Near zero on a grippy floor at low speed; wheel slip,
// motor lag and the caster make it grow.

#include <vector>

#include "controllers/core/types.hpp"

namespace protean::sim::metrics {

class CommandTracker {
 public:
  explicit CommandTracker(double window_s) : window_s_(window_s) {}

  /// At a control tick: `real` is the robot's pose now, `command` what was in force
  /// since the previous tick, `dt_s` the time since then.
  void advance(const controllers::Pose2& real, const controllers::DriveCommand& command, double dt_s);

  /// The kinematic pose now, and its distance to the last real pose.
  const controllers::Pose2& kinematic_pose() const { return kinematic_; }
  double current_error_m() const { return current_error_m_; }
  /// The error at the end of every completed window.
  const std::vector<double>& window_errors_m() const { return window_errors_m_; }

 private:
  double window_s_;
  bool started_ = false;
  double in_window_s_ = 0.0;
  controllers::Pose2 kinematic_;
  double current_error_m_ = 0.0;
  std::vector<double> window_errors_m_;
};

}  // namespace protean::sim::metrics
