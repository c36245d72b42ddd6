#pragma once
// The last word before a command leaves an avoider. Forward speed is limited either by
// the free distance straight ahead in a body-wide corridor (boundary following, Bug:
// a turn that cuts a corner slows and turns instead of touching), or by the braking
// distance along the arc the command drives (motion to a goal or an obstacle's end: a
// turn away from an obstacle ahead is driven at speed, a course into it brakes in time).
// And a reflex when an obstacle is already closer than the body plus a margin on any
// side (a corner passed diagonally): creep ahead or back, turning slowly, and only the
// way the body's corners do not sweep into a hit. The creep goes the way the avoider
// drives where that way is usable, then keeps the way it took while that stays usable
// (chosen afresh every tick by which way has more room, the choice flips as a far corner
// enters and leaves the corridor, and the robot rocks to and fro on the spot for ever),
// turning round only when the avoider drives the other way 10 control ticks in a row. A
// turn it cannot make on the spot it makes on the move, on an arc as gentle as keeps the
// footprint's margin; asked to turn on the spot beside a wall, it creeps the way whose
// arc takes it off the wall (creeping straight along it, it would stay in the reflex).
// Still for 5 s in the reflex (turning as asked one way and then the other, on the spot),
// it creeps a usable way whatever the avoider asks; still beside an obstacle for 10 s (a
// corner too narrow to turn in), it goes back the way it came: the last commands it gave,
// negated, the latest first, slowed to the creep (same path, more ticks), while each step
// keeps the footprint off every hit, until clear of the reflex distance; the avoider
// learns that it was unwound. With no way in to go back along (put there by hand, or an
// unwind that ran out), it plans its way out instead: the smallest turn on the spot after
// which a straight creep ahead or back leaves the reflex distance, both keeping the
// footprint's 3 cm margin from the hits it sees (or as much of it as the robot has where
// it stands). Confined within 0.15 m of one spot for 30 s beside an obstacle (rocking to
// and fro between two hits, more than the 3 cm that counts as still, so never wedged),
// it plans its way out the same way: the commands it gave are the rocking, not the way
// in. Outside the reflex, a turn whose swing would bring a corner of the footprint
// within that margin (the rear corners swing wider about the axle than the reflex
// distance) is made on the move instead, at the creep on an arc as gentle as keeps the
// margin; where no arc does, after a straight creep.

#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "controllers/avoiders/scan_geometry.hpp"
#include "controllers/core/body_footprint.hpp"
#include "controllers/core/types.hpp"

namespace protean::controllers {

struct SpeedGuardConfig {
  double half_width_m = 0.2;          ///< body half-width plus margin (m)
  double stop_m = 0.2;                ///< free distance (from the centre) at which v drops to 0 (m)
  double slow_m = 0.35;               ///< free distance below which v is scaled down (m)
  double brake_mps2 = 0.5;            ///< on an arc: the deceleration counted on (the acceleration limit) (m/s^2)
  double arc_room_m = 0.3;            ///< on an arc only with no hit nearer than this (m)
  double too_close_m = 0.23;          ///< any hit nearer than this (from the centre) triggers the reflex (m)
  double creep_mps = 0.05;            ///< the reflex's speed away from the obstacle (m/s)
  double creep_yaw_rate_radps = 0.4;  ///< the reflex's yaw-rate limit (rad/s)
  BodyFootprint body;                 ///< the robot's footprint, and the point it turns about on the spot
};

/// The guard of an avoider that keeps `clearance_m`: a body-wide corridor (0.7 x the
/// clearance), stopping 2 cm inside the clearance, slowing from 0.1 m beyond it; on an
/// arc, braking at `brake_mps2` to stop where the corridor would.
SpeedGuardConfig speed_guard_for(double clearance_m, double brake_mps2 = 0.5, const BodyFootprint& body = {});

/// The free distance along the robot's heading inside the corridor (max range if free).
double free_distance_ahead(const Pose2& pose, const ScanPoints& points, double half_width_m);

class SpeedGuard {
 public:
  explicit SpeedGuard(const SpeedGuardConfig& config) : config_(config) {}

  /// The reflex, then speed by the free distance straight ahead.
  DriveCommand straight(const DriveCommand& command, const Pose2& pose, const ScanPoints& points);

  /// The reflex, then speed by the braking distance along the command's arc: the fastest
  /// at which the robot can still stop before the body-wide band would come within the
  /// stop distance of a hit. With a hit nearer than `arc_room_m`, as `straight`.
  DriveCommand on_arc(const DriveCommand& command, const Pose2& pose, const ScanPoints& points);

  /// Whether an unwind has ended since the last call (and forgets it): the way the avoider
  /// was going led into a wedge.
  bool take_unwound() { return std::exchange(unwound_, false); }

  /// Forgets the way the reflex was creeping (a new goal, or out of the reflex).
  void reset() {
    creep_sign_ = 0;
    asked_sign_ = 0;
    asked_ticks_ = 0;
  }

  /// The way the reflex is creeping: +1 ahead, -1 back, 0 not creeping.
  int creep_sign() const { return creep_sign_; }

 private:
  std::optional<DriveCommand> reflex(const DriveCommand& command, const Pose2& pose, const ScanPoints& points);
  /// The arc guard after the reflex.
  DriveCommand arc_command(const DriveCommand& command, const Pose2& pose, const ScanPoints& points);
  /// Going back the way it came, when wedged; empty when not.
  std::optional<DriveCommand> unwind(const Pose2& pose, const ScanPoints& points);
  /// Keeps a command given, for an unwind.
  DriveCommand remember(const DriveCommand& command);
  /// A way out planned from where the robot stands: turn on the spot to `yaw_rad`, then
  /// creep straight (`sign` +1 ahead, -1 back) until clear of the reflex, at most `shift_m`.
  struct Escape {
    double yaw_rad = 0.0;
    int sign = 0;
    double shift_m = 0.0;
    double keep_m = 0.0;  ///< the footprint's margin from the hits the plan keeps (m)
    bool turned = false;
    Eigen::Vector2d from_m{0.0, 0.0};  ///< where the creep began
  };
  /// The way out from `pose`, if there is one, that leaves the pose point `clear_m` from
  /// every hit.
  static std::optional<Escape> plan_escape(const Pose2& pose, const ScanPoints& points, const SpeedGuardConfig& config,
                                           double clear_m);
  /// The next step of a planned way out; empty when it has ended.
  std::optional<DriveCommand> escape_step(const Pose2& pose, const ScanPoints& points);

  SpeedGuardConfig config_;
  int creep_sign_ = 0;
  int asked_sign_ = 0;                       ///< the way the avoider's command drove on the last reflex tick
  int asked_ticks_ = 0;                      ///< reflex ticks in a row it has driven that way
  Eigen::Vector2d still_at_m_{0.0, 0.0};     ///< where the robot has stood still since
  int still_ticks_ = 0;                      ///< guard calls in a row within kStillM of it
  Eigen::Vector2d confined_at_m_{0.0, 0.0};  ///< where the robot has been confined since
  int confined_ticks_ = 0;                   ///< guard calls in a row within kConfinedM of it
  std::deque<DriveCommand> history_;         ///< the commands given, the latest last
  std::optional<std::size_t> unwinding_;     ///< the next command to undo, while unwinding
  std::size_t unwound_ticks_ = 0;
  double unwind_done_ = 0.0;  ///< the share of the command being undone that is undone
  bool unwound_ = false;
  std::optional<Escape> escape_;
};

}  // namespace protean::controllers
