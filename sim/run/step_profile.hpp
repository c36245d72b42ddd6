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
  double record_s = 0.0;   ///< handing trajectory rows and the adversaries' samples to the pipeline
  /// Beside the loop: the recording pipeline's processing of the rows and samples, on its
  /// thread (without one, the loop does it, and it is inside the phases above too).
  double beside_s = 0.0;
  /// Of the phases above, the time the loop waited for the pipeline's thread (behind it).
  double waiting_s = 0.0;
  std::int64_t steps = 0;

  /// The loop's own wall time (the phases of the tick order).
  double total_s() const { return sense_s + decide_s + physics_s + observe_s + record_s; }
};

}  // namespace protean::sim
