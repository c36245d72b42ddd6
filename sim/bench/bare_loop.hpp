#pragma once
// The floor of a run's cost: the scenario's Bullet world and robot stepped with given
// wheel torques and nothing else (no sensing, controllers, motor loops, slip
// bookkeeping, checks or recording). Benchmarks compare the full pipeline against it.
//
// The torques are the ones a pipeline run applied, step by step: nothing but the torques
// moves the robot, so the bare loop then retraces that run's motion exactly and costs
// Bullet what the run cost it. Constant torques are no floor for this robot: open loop
// it speeds up, slews and spins on its caster, which costs Bullet more a step than the
// run did; torques held over a control period make it rock on more contact points.

#include <cstdint>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace protean::sim::bench {

struct WheelTorques {
  double left_nm = 0.0;
  double right_nm = 0.0;
};

struct BareLoopResult {
  std::int64_t steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  ///< stepping only: building the world is not counted
  double final_x_m = 0.0;
  double final_y_m = 0.0;
  double real_time_factor() const { return wall_time_s > 0.0 ? sim_time_s / wall_time_s : 0.0; }
};

/// Steps the scenario's world once per entry of `torques`.
BareLoopResult run_bare_loop(const Scenario& scenario, const std::vector<WheelTorques>& torques);

}  // namespace protean::sim::bench
