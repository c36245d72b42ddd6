#pragma once
// Wheel speed-loop gains that are stable by construction for the robot at hand.
//
// The loop is a PI on wheel speed run once per physics step of dt: torque
// tau_k = kp e_k + I_k, I_k = I_{k-1} + ki dt e_k, e = target - speed. On a wheel that
// slips (or is off the ground) the plant is the wheel's own axle inertia J_w alone, and
// the error then obeys e_{k+1} = (2 - a - b) e_k - (1 - a) e_{k-1} with a = kp dt / J_w,
// b = ki dt^2 / J_w: stable if and only if 0 < a < 2 - b / 2 (Jury's test). With the
// wheel on the ground it also drives its share of the robot, J = J_w + m r^2 / 2 (half
// the whole robot's mass at the rim: both wheels share the translation), and the loop's
// crossover is about kp / J.
//
// Design from a bandwidth f: kp = J (2 pi f), lowered to J_w / dt where that is less
// (a = 1: a slipping wheel reaches its target in one step, without overshoot), and the
// integral zero at half the crossover: ki = kp (kp / J) / 2 (63 deg of phase margin on
// the ground; b = ki dt^2 / J_w <= (kp dt / J_w)^2 J_w / (2 J) <= 1/2, so the design is
// always inside the bound above).

#include <optional>

namespace protean::sim {

struct WheelInertia {
  double axle_kgm2 = 0.0;    ///< the wheel alone about its axle
  double loaded_kgm2 = 0.0;  ///< with its share of the robot: axle + m_robot r^2 / 2
};

struct MotorGains {
  double kp_nm_per_radps = 0.0;
  double ki_nm_per_rad = 0.0;
  double crossover_hz = 0.0;  ///< kp / (2 pi J_loaded): the loop's bandwidth on the ground
  bool lowered = false;       ///< the design's kp was lowered to the slipping-wheel limit
};

/// Gains for a crossover of `bandwidth_hz` on `wheel` at physics step `dt_s`; an explicit
/// gain replaces its designed value (a missing ki then follows from the kp in force).
MotorGains design_motor_gains(double bandwidth_hz, std::optional<double> kp_nm_per_radps,
                              std::optional<double> ki_nm_per_rad, const WheelInertia& wheel, double dt_s);

/// Jury's test above for a free wheel of axle inertia `axle_kgm2`.
bool speed_loop_stable(double kp_nm_per_radps, double ki_nm_per_rad, double axle_kgm2, double dt_s);

/// The largest kp (exclusive) that keeps the loop stable with this ki.
double max_stable_kp(double ki_nm_per_rad, double axle_kgm2, double dt_s);

}  // namespace protean::sim
