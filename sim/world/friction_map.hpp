#pragma once
// Ground friction by position: the ground's coefficient, or a patch's where one covers
// the point (later patches win).

#include <Eigen/Core>

#include "sim/world/world_config.hpp"

namespace protean::sim {

class FrictionMap {
 public:
  explicit FrictionMap(GroundConfig ground) : ground_(std::move(ground)) {}
  double friction_at(const Eigen::Vector2d& p_W) const;
  const GroundConfig& ground() const { return ground_; }

 private:
  GroundConfig ground_;
};

}  // namespace protean::sim
