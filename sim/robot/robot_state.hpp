#pragma once
// What an engine reports of the robot after a step: its wheels (when it has any) and
// its chassis velocity. Plain values, no physics engine types.

namespace protean::sim {

enum class WheelSide { left = 0, right = 1 };

/// A driven wheel's state after a physics step.
struct WheelState {
  double speed_radps = 0.0;        ///< forward-positive spin relative to the chassis
  double target_radps = 0.0;       ///< the motor's speed target
  double torque_nm = 0.0;          ///< torque applied this step (forward-positive)
  double slip_ratio = 0.0;         ///< (omega r - v) / max(|omega r|, |v|, eps)
  double lateral_slip_mps = 0.0;   ///< wheel-centre velocity along the axle
  double contact_speed_mps = 0.0;  ///< wheel-centre velocity along the rolling direction
  bool in_contact = false;
};

/// Chassis velocity in its heading frame (x forward, y left), and the yaw rate.
struct BodyVelocity {
  double forward_mps = 0.0;
  double lateral_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

}  // namespace protean::sim
