#pragma once
// Where a run's wall time goes, phase by phase of the tick order (simulation.hpp).
// Filled only when a profile is asked for: the clock reads cost about 1 % of a step.

#include <cstdint>

namespace protean::sim {

struct StepProfile {
  double sense_s = 0.0;    ///< ray casts of the real world
  double decide_s = 0.0;   ///< mission, FTO injector and filters, avoider, command limits
  double physics_s = 0.0;  ///< wheel PI loops and the Bullet step
  double observe_s = 0.0;  ///< slip and contact bookkeeping, blow-up checks
  double record_s = 0.0;   ///< trajectory rows and the metrics' samples
  std::int64_t steps = 0;

  double total_s() const { return sense_s + decide_s + physics_s + observe_s + record_s; }
};

}  // namespace protean::sim
