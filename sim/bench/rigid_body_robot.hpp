#pragma once
// The yardstick for the robot model's cost: the scenario's robot built the way a user
// writes it in plain Bullet, from rigid bodies and typed constraints. A chassis
// btRigidBody, each wheel a btRigidBody on a btHingeConstraint driven by a torque (and
// its reaction on the chassis), each caster a ball on a btPoint2PointConstraint (a skid
// becomes a ball where it touches the ground), any other link on a btFixedConstraint,
// Bullet's btSequentialImpulseConstraintSolver with the
// scenario's iterations and two friction directions, the ground plane and the
// scenario's obstacles, double precision like ours. Same shapes, masses, inertias,
// friction coefficients and wheel-loop gains (designed for its own rate) as the
// multibody robot; none of our contact rules.
//
// Its wheels follow the wheel-speed targets a pipeline run set, step by step, through
// the same PI motors, so it drives that run's manoeuvres. It is another model and does
// not retrace the run's path: it measures what a step of such a robot costs Bullet, not
// how it moves. Light wheels under a heavy chassis (burger_bot's) lag behind their
// targets, as chains of very unequal masses do in maximal coordinates; the bench prints
// how far it drove beside the run's path.

#include <cstdint>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace protean::sim::bench {

struct WheelTargets {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

struct RigidBodyRobotResult {
  std::int64_t steps = 0;
  std::int64_t physics_hz = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  ///< stepping (motors and Bullet) only: building the world is not counted
  double path_m = 0.0;       ///< distance the chassis travelled in the plane
  double us_per_step() const { return steps > 0 ? wall_time_s / static_cast<double>(steps) * 1e6 : 0.0; }
  /// Wall milliseconds per simulated second: the cost that compares models stepped at
  /// different rates.
  double ms_per_sim_s() const { return sim_time_s > 0.0 ? wall_time_s / sim_time_s * 1e3 : 0.0; }
};

/// Steps the rigid-body robot at `physics_hz` for as long as `targets` lasts; `targets`
/// holds one entry per step of a run at `targets_hz`.
RigidBodyRobotResult run_rigid_body_robot(const Scenario& scenario, const std::vector<WheelTargets>& targets,
                                          std::int64_t targets_hz, std::int64_t physics_hz);

}  // namespace protean::sim::bench
