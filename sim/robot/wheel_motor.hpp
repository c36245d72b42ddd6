#pragma once
// A wheel's motor: a PI loop on wheel angular speed that outputs a torque saturated at
// the torque limit, with anti-windup (the integrator stops while saturated). It also
// watches itself: a wheel spinning far faster than its target while the torque is
// saturated against it is a loop that has run away (gains too high for the wheel).

namespace protean::sim {

struct WheelMotorConfig {
  double kp_nm_per_radps = 0.08;
  double ki_nm_per_rad = 1.0;
  double torque_limit_nm = 0.5;
  double max_speed_radps = 20.0;  ///< targets are clamped to +-this
};

/// A wheel faster than its target by more than max(this, |target|) is "far above" it.
inline constexpr double kRunawayExcessRadps = 1.0;

class WheelMotor {
 public:
  explicit WheelMotor(WheelMotorConfig config) : config_(config) {}

  void set_target(double speed_radps);
  double target_radps() const { return target_radps_; }
  /// The torque (N m) for this physics step, given the measured wheel speed.
  double torque(double measured_radps, double dt_s);
  double last_torque_nm() const { return last_torque_nm_; }
  /// How long (s) the wheel has been far above its target with the torque saturated,
  /// without a break.
  double runaway_s() const { return runaway_s_; }
  const WheelMotorConfig& config() const { return config_; }

 private:
  WheelMotorConfig config_;
  double target_radps_ = 0.0;
  double integral_nm_ = 0.0;  ///< ki * integrated speed error
  double last_torque_nm_ = 0.0;
  double runaway_s_ = 0.0;
};

}  // namespace protean::sim
