#pragma once
// How the robot answered each FTO while it was active: its mean forward speed, how far
// it moved sideways from the line it was driving along when the FTO appeared (measured
// when the FTO vanished), and the largest heading change since the FTO appeared. The
// zig-zag the method exists for, per FTO (ftos.csv), observed at the control rate.

#include <cstdint>
#include <vector>

#include "controllers/core/types.hpp"

namespace protean::sim::metrics {

struct FtoResponse {
  std::int64_t index = 0;               ///< the FTO's 1-based index
  double mean_forward_mps = 0.0;        ///< mean forward speed while active (m/s)
  double sideways_m = 0.0;              ///< off the line driven at its appearance, when it vanished; + left (m)
  double max_heading_change_rad = 0.0;  ///< largest |heading - heading at appearance| while active
};

class FtoResponseTracker {
 public:
  /// At each control tick: the active FTO's index (0: none), the pose and forward speed.
  void observe(std::int64_t active_index, const controllers::Pose2& pose, double forward_mps);
  /// Closes an FTO still active when the run ends.
  void finish();
  const std::vector<FtoResponse>& responses() const { return responses_; }

 private:
  void close();

  std::int64_t active_ = 0;
  controllers::Pose2 start_;
  controllers::Pose2 last_;
  double speed_sum_ = 0.0;
  std::int64_t samples_ = 0;
  double max_turn_rad_ = 0.0;
  std::vector<FtoResponse> responses_;
};

}  // namespace protean::sim::metrics
