#pragma once
// A sensor filter changes a scan before the avoider sees it (the FTO injector is one).

#include <Eigen/Core>

#include "controllers/core/types.hpp"

namespace protean::controllers {

/// What a filter may know at a control tick.
struct FilterContext {
  double t_s = 0.0;
  Pose2 pose;
  Eigen::Vector2d goal_m{0.0, 0.0};
  bool avoiding = false;       ///< the avoider was going round an obstacle at the last control tick
  double no_progress_s = 0.0;  ///< time since the mission last came nearer its goal (s)
};

class SensorFilter {
 public:
  virtual ~SensorFilter() = default;
  virtual void apply(const FilterContext& context, RangeScan& scan) = 0;
};

}  // namespace protean::controllers
