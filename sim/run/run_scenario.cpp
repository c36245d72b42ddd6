#include "sim/run/run_scenario.hpp"

#include "sim/run/atomic_file.hpp"

namespace protean::sim {

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  write_resolved_scenario(options.out_dir, scenario);
  // No physical world in this build yet: the run folder is valid but holds no motion.
  AtomicOutputFile trajectory(options.out_dir / "trajectory.csv");
  trajectory.stream() << "t_s,x_m,y_m,yaw_rad,v_forward_mps,v_lateral_mps,omega_radps,"
                         "left_speed_radps,left_torque_nm,left_slip,right_speed_radps,"
                         "right_torque_nm,right_slip\n";
  trajectory.commit();
  RunResult result;
  result.status = RunStatus::not_simulated;
  result.message = "this build has no physical world yet: nothing was simulated";
  write_summary(options.out_dir, scenario, result);
  return result;
}

}  // namespace protean::sim
