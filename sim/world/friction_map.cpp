#include "sim/world/friction_map.hpp"

namespace protean::sim {

double FrictionMap::friction_at(const Eigen::Vector2d& p_W) const {
  for (auto it = ground_.patches.rbegin(); it != ground_.patches.rend(); ++it) {
    if (p_W.x() >= it->min_m.x() && p_W.x() <= it->max_m.x() && p_W.y() >= it->min_m.y() && p_W.y() <= it->max_m.y()) {
      return it->friction;
    }
  }
  return ground_.friction;
}

}  // namespace protean::sim
