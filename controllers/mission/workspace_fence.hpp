#pragma once
// The border as the avoider senses it: a virtual fence. Every ray reads
// min(range, distance to the border of W), so the avoider keeps its clearance from the
// border as from a wall and goes round an obstacle near it on the side inside W, with
// no wall in the world (workspace.walls: false). The run puts it first in the filter
// chain, so the FTO injector sees the border as it sees real obstacles. With walls the
// real walls stand on the border and the fence adds nothing.

#include "controllers/core/sensor_filter.hpp"
#include "controllers/mission/workspace.hpp"

namespace protean::controllers {

class WorkspaceFence final : public SensorFilter {
 public:
  explicit WorkspaceFence(const Workspace& workspace) : workspace_(workspace) {}
  void apply(const FilterContext& context, RangeScan& scan) override;

 private:
  Workspace workspace_;
};

}  // namespace protean::controllers
