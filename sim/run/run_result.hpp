#pragma once
// How a run ended and what it cost.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace protean::sim {

enum class RunStatus {
  completed,         ///< every mission lap done
  duration_reached,  ///< duration_s ran out first
  physics_error,     ///< non-finite or runaway state: the run stopped there
  motor_error,       ///< a wheel's speed loop ran away (far above its target, torque saturated)
  stuck,             ///< no progress toward the waypoint for mission.stuck_timeout_s
  unreachable,       ///< the avoider went all the way round the obstacle in its way (no FTO involved)
  left_workspace,    ///< the robot drove out of the workspace rectangle (an open one: no walls)
  avoider_error,     ///< the avoider failed (a Python avoider raised): the run stopped at that tick
  interrupted,       ///< SIGINT/SIGTERM, or stopped by hand
  output_error,      ///< a file could not be written (disk full, folder gone): nothing is complete
};

std::string_view to_string(RunStatus status);

/// True for the ways a run may end that are not failures.
inline bool is_success(RunStatus status) {
  return status == RunStatus::completed || status == RunStatus::duration_reached;
}

/// Where and when a robot body started touching a real obstacle.
struct CollisionEvent {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
};

struct RunResult {
  RunStatus status = RunStatus::completed;
  std::string message;       ///< what happened, for people (empty when all went well)
  double sim_time_s = 0.0;   ///< simulated time reached (s)
  double wall_time_s = 0.0;  ///< wall-clock time of the simulation loop (s)
  std::int64_t physics_steps = 0;
  std::int64_t laps_completed = 0;
  double path_length_m = 0.0;                    ///< distance the chassis drove (sampled at the sensing rate) (m)
  std::int64_t collisions = 0;                   ///< contacts of a robot body with a real obstacle
  std::int64_t ftos = 0;                         ///< FTOs that appeared
  std::vector<CollisionEvent> collision_events;  ///< the first kMaxCollisionEvents
  static constexpr std::size_t kMaxCollisionEvents = 100;
  double error_time_s = 0.0;                       ///< when a physics_error happened (s)
  std::optional<double> max_joint_offset_error_m;  ///< worst joint pivot mismatch seen; none without joints (m)

  double real_time_factor() const { return wall_time_s > 0.0 ? sim_time_s / wall_time_s : 0.0; }
};

}  // namespace protean::sim
