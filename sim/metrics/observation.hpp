#pragma once
// What an outside observer sees of a run at one tick: the chassis position at that time,
// the waypoint the mission is heading for and the lap under way. The adversaries are fed
// nothing else (DESIGN.md, "Adversaries"); the run hands them these samples in batches,
// away from its physics step (sim/run/recording_pipeline.hpp).

#include <cstdint>

#include <Eigen/Core>

namespace protean::sim::metrics {

struct Observation {
  /// Which observers take this sample: the sensing-rate ones (the snipers, the tracking
  /// filters, the dodge detector), the control-rate one (the ambusher), or both.
  enum Flags : std::uint8_t {
    kSensed = 1,
    kControl = 2,
    /// The run's second part (half its laps done) starts after this sample: the
    /// self-tuning snipers choose here.
    kSecondPartAfter = 4,
  };
  double t_s = 0.0;
  Eigen::Vector2d position_m{0.0, 0.0};
  std::uint32_t goal_index = 0;  ///< the mission's goal waypoint before this tick's update
  std::int64_t lap = 1;          ///< the lap under way (1-based: laps completed + 1)
  std::uint8_t flags = 0;
};

}  // namespace protean::sim::metrics
