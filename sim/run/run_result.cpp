#include "sim/run/run_result.hpp"

namespace protean::sim {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::duration_reached:
      return "duration_reached";
    case RunStatus::physics_error:
      return "physics_error";
    case RunStatus::motor_error:
      return "motor_error";
    case RunStatus::stuck:
      return "stuck";
    case RunStatus::unreachable:
      return "unreachable";
    case RunStatus::left_workspace:
      return "left_workspace";
    case RunStatus::avoider_error:
      return "avoider_error";
    case RunStatus::interrupted:
      return "interrupted";
    case RunStatus::output_error:
      return "output_error";
  }
  return "unknown";
}

}  // namespace protean::sim
