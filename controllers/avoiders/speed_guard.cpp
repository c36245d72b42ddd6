#include "controllers/avoiders/speed_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace protean::controllers {

namespace {
constexpr double kCreepRoomM = 0.02;   ///< room beyond the reflex distance a creep needs (m)
constexpr double kTurnProbeRad = 0.1;  ///< how far a turn is tried ahead of time (rad)
constexpr double kStandingProbeRad =
    0.04;                              ///< standing, turned to the margin in finer steps: about two ticks' turn (rad)
constexpr double kTurnMarginM = 0.03;  ///< a turn may bring the footprint this near a hit, no nearer (m)
constexpr double kCreepProbeM = 0.05;  ///< how far a creep is tried ahead of time (m)
constexpr double kCreepFloorM = 0.02;  ///< a creep may bring the footprint this near a hit, no nearer (m)
constexpr int kAskedTicks = 10;        ///< ticks in a row the avoider must drive the other way to turn a creep round
constexpr double kStillM = 0.03;       ///< a robot within this of one spot is standing still (m)
constexpr int kStillTicksKept = 10;    ///< commands given this long still are kept; later ones not
constexpr int kStandingTicks = 100;    ///< still (5 s at 20 Hz) in the reflex: a usable way is crept regardless
constexpr int kWedgedTicks = 200;      ///< still beside an obstacle 10 s: unwinding
constexpr double kConfinedM = 0.15;    ///< a robot within this of one spot is confined there (m)...
constexpr int kConfinedTicks = 600;    ///< ...and 30 s of it beside an obstacle: a way out is planned
constexpr std::size_t kHistoryTicks = 200;   ///< commands remembered for an unwind (10 s at 20 Hz)
constexpr std::size_t kMinUnwindTicks = 20;  ///< an unwind goes back at least this many commands
constexpr double kStepS = 0.05;              ///< an unwind step is checked a control tick ahead (s)
constexpr double kUnwindFloorM = 0.005;      ///< ...and may bring the footprint this near a hit, no nearer (m)
constexpr double kUnwindClearM = 0.05;       ///< ...and until the nearest hit is this beyond the reflex distance (m)
constexpr double kArcProbeS = 1.0;           ///< a creep's arc is tried this far ahead of time (s)
constexpr int kArcProbeSteps = 8;            ///< ...in this many steps
constexpr int kArcTries = 5;                 ///< arcs tried: the asked turn rate, then halved, four times
constexpr double kEscapeTurnStepRad = 0.02;  ///< a way out's turn is tried in steps this fine (rad)
constexpr double kEscapeShiftStepM = 0.01;   ///< ...and its creep in steps this fine (m)
constexpr double kEscapeShiftMaxM = 0.6;     ///< ...no longer than this (m)
constexpr double kEscapeOvershootM = 0.1;    ///< a way out creeps at most this beyond its plan (m)

/// The least distance from the hits to the body's rectangle after moving `shift_m`
/// along the heading and then turning `turn_rad` on the spot (about the axle).
double footprint_clearance(const Pose2& pose, const ScanPoints& points, const SpeedGuardConfig& config, double turn_rad,
                           double shift_m = 0.0) {
  const double yaw = pose.yaw_rad + turn_rad;
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  // The axle stays put: the pose point moves round it.
  const Eigen::Vector2d axle = pose.position_m() + (shift_m + config.body.turn_centre_x_m) * pose.heading();
  const Eigen::Vector2d centre = axle - config.body.turn_centre_x_m * heading;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d r = points.point_W[i] - centre;
    const double along = r.dot(heading);
    const double across = r.dot(left);
    const double dx = std::max({along - config.body.front_m, -config.body.back_m - along, 0.0});
    const double dy = std::max(std::abs(across) - config.body.half_width_m, 0.0);
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

/// Where an arc the unicycle drives at (v, omega) for `duration_s` (about the axle, as the
/// robot turns) takes the robot, and the least footprint clearance on the way, checked in
/// `steps` steps.
struct ArcProbe {
  double clearance_m = std::numeric_limits<double>::infinity();
  Pose2 end;
};

ArcProbe probe_arc(const Pose2& pose, const ScanPoints& points, const SpeedGuardConfig& config, double v_mps,
                   double omega_radps, double duration_s, int steps) {
  const double c = config.body.turn_centre_x_m;
  Eigen::Vector2d axle = pose.position_m() + c * pose.heading();
  double yaw = pose.yaw_rad;
  const double dt = duration_s / steps;
  ArcProbe probe;
  for (int k = 0; k < steps; ++k) {
    // Exact on the circle: the chord, along the mid-step heading.
    const double mid = yaw + 0.5 * omega_radps * dt;
    const double chord =
        std::abs(omega_radps * dt) > 1e-9 ? 2.0 * v_mps / omega_radps * std::sin(0.5 * omega_radps * dt) : v_mps * dt;
    axle += chord * Eigen::Vector2d(std::cos(mid), std::sin(mid));
    yaw += omega_radps * dt;
    probe.end = pose;
    probe.end.yaw_rad = yaw;
    probe.end.x_m = axle.x() - c * std::cos(yaw);
    probe.end.y_m = axle.y() - c * std::sin(yaw);
    probe.clearance_m = std::min(probe.clearance_m, footprint_clearance(probe.end, points, config, 0.0));
  }
  return probe;
}

/// A turn made on the move at the creep (`sign` +1 ahead, -1 back): the first of the
/// asked rate and its halves (kArcTries in all) whose second-long arc keeps the footprint
/// `keep_m` from every hit, with the arc's end; empty when none does.
struct CreepArcProbe {
  double omega_radps;
  Pose2 end;
};
std::optional<CreepArcProbe> gentlest_creep_arc(const Pose2& pose, const ScanPoints& points,
                                                const SpeedGuardConfig& config, int sign, double omega_radps,
                                                double keep_m) {
  for (int k = 0; k < kArcTries; ++k, omega_radps *= 0.5) {
    const ArcProbe probe =
        probe_arc(pose, points, config, sign * config.creep_mps, omega_radps, kArcProbeS, kArcProbeSteps);
    if (probe.clearance_m >= keep_m) return CreepArcProbe{omega_radps, probe.end};
  }
  return std::nullopt;
}

}  // namespace

double free_distance_ahead(const Pose2& pose, const ScanPoints& points, double half_width_m) {
  const Eigen::Vector2d x = pose.position_m();
  const Eigen::Vector2d u = pose.heading();
  double free = points.max_range_m;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (!points.hit[i]) continue;
    const Eigen::Vector2d p = points.point_W[i] - x;
    const double along = p.dot(u);
    const double lateral = std::abs(p.x() * u.y() - p.y() * u.x());
    if (along > 0.0 && lateral < half_width_m) free = std::min(free, along);
  }
  return free;
}

SpeedGuardConfig speed_guard_for(double clearance_m, double brake_mps2, const BodyFootprint& body) {
  constexpr double kBodyShare = 0.7;  // the robot's circumscribed radius as a share of the clearance
  SpeedGuardConfig config;
  config.half_width_m = kBodyShare * clearance_m;
  config.stop_m = clearance_m - 0.02;
  config.slow_m = clearance_m + 0.1;
  config.too_close_m = kBodyShare * clearance_m + 0.02;
  config.brake_mps2 = brake_mps2;
  config.arc_room_m = clearance_m;
  config.body = body;
  return config;
}

std::optional<DriveCommand> SpeedGuard::reflex(const DriveCommand& command, const Pose2& pose,
                                               const ScanPoints& points) {
  const SpeedGuardConfig& config = config_;
  const Eigen::Vector2d x = pose.position_m();
  std::optional<Eigen::Vector2d> nearest;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (!nearest || (points.point_W[i] - x).norm() < (*nearest - x).norm()))
      nearest = points.point_W[i];
  }
  if (!nearest || (*nearest - x).norm() >= config.too_close_m) {
    reset();
    return std::nullopt;
  }
  // Creep ahead or back: a way has room when a corridor as wide as the body is free
  // beyond the reflex distance (not the guard's wider corridor, or the obstacle beside
  // the robot that triggered the reflex blocks both ways), and is usable when creeping
  // keeps the footprint 2 cm clear (below the 3 cm a turn keeps: a robot turned to its
  // margin beside a wall may still creep along it, a hair off parallel). The way taken
  // is kept while usable: chosen afresh every tick (by room, or by which way the
  // avoider's command happens to drive as its heading error swings about 90 deg), the
  // choice flips and the robot rocks on the spot for ever. The first way is the one the
  // avoider drives, where usable: the reflex gets the robot on past a corner it is
  // passing, not back where the avoider drives it in again; and the creep turns round
  // when the avoider drives the other way for kAskedTicks in a row (or a creep kept for
  // ever backs the robot round an obstacle at its side).
  Pose2 reversed = pose;
  reversed.yaw_rad += std::numbers::pi;
  const double body_corridor_m = config.body.half_width_m + kCreepRoomM;
  const double ahead = free_distance_ahead(pose, points, body_corridor_m);
  const double behind = free_distance_ahead(reversed, points, body_corridor_m);
  const double now = footprint_clearance(pose, points, config, 0.0);
  const auto usable = [&](int sign) {
    return (sign > 0 ? ahead : behind) > config.too_close_m + kCreepRoomM &&
           footprint_clearance(pose, points, config, 0.0, sign * kCreepProbeM) >= std::min(now, kCreepFloorM);
  };
  const auto distance_after = [&](int sign) {
    return nearest_hit_distance(points, x + sign * kCreepProbeM * pose.heading());
  };
  const int wanted = command.v_mps > 0.0 ? 1 : (command.v_mps < 0.0 ? -1 : 0);
  const double omega_wanted =
      std::clamp(command.omega_radps, -config.creep_yaw_rate_radps, config.creep_yaw_rate_radps);
  // Turning swings the corners about the axle: a turn is taken while the footprint keeps
  // a margin from every hit (a corner may come nearer, down to the margin: turning away
  // from a wall beside the robot swings the rear toward it, and without that turn a
  // robot creeping along a wall a little too close never gets off it).
  const auto turns = [&](double omega, double probe_rad) {
    return omega != 0.0 &&
           footprint_clearance(pose, points, config, std::copysign(probe_rad, omega)) >= std::min(now, kTurnMarginM);
  };
  // A turn the robot cannot make on the spot it may make on the move: on a gentle arc the
  // corners sweep less (parallel to a wall and too near it to turn, the robot drives off
  // it on an arc the way the avoider asks to turn; creeping straight along the wall it
  // would stay in the reflex for ever). The asked rate, else gentler: the first whose arc
  // keeps the turn's margin for a second's creep (the whole margin, even when the robot
  // is already nearer: the hits sample a wall, and an arc that only keeps the footprint
  // as near as it is swung a corner between two of them over the workspace's border).
  // And how far the arc takes the robot sideways off the nearest hit: its axle, the point
  // the arc carries, across the heading (the distance to the nearest of the sampled hits
  // jumps from ray to ray by more than a gentle arc gains).
  struct CreepArc {
    double omega_radps;
    double gain_m;
  };
  const double turn_centre_m = config.body.turn_centre_x_m;
  const Eigen::Vector2d axle = x + turn_centre_m * pose.heading();
  const Eigen::Vector2d left(-pose.heading().y(), pose.heading().x());
  const Eigen::Vector2d away = (axle - *nearest).dot(left) >= 0.0 ? left : Eigen::Vector2d(-left);
  const auto creep_arc = [&](int sign, double omega) -> std::optional<CreepArc> {
    if (sign == 0 || omega == 0.0) return std::nullopt;
    const auto arc = gentlest_creep_arc(pose, points, config, sign, omega, kTurnMarginM);
    if (!arc) return std::nullopt;
    const Eigen::Vector2d axle_end = arc->end.position_m() + turn_centre_m * arc->end.heading();
    return CreepArc{arc->omega_radps, (axle_end - axle).dot(away)};
  };
  // The way the avoider drives, and for how many ticks in a row.
  asked_ticks_ = wanted != 0 && wanted == asked_sign_ ? asked_ticks_ + 1 : (wanted != 0 ? 1 : 0);
  asked_sign_ = wanted;
  if (creep_sign_ != 0 && wanted == -creep_sign_ && asked_ticks_ >= kAskedTicks && usable(wanted)) {
    // The avoider has driven the other way for a while (not a tick's flicker of its
    // command): the creep follows it.
    creep_sign_ = wanted;
  } else if (creep_sign_ == 0 || !usable(creep_sign_)) {
    // No way taken yet, or the way taken has run out: the way the avoider drives if
    // usable; else turn as it asks, standing (in fine steps, up to the margin: a turn
    // made bit by bit between short creeps); else the usable way that leaves the nearest
    // hit farther.
    creep_sign_ = 0;
    if (wanted != 0 && usable(wanted)) {
      creep_sign_ = wanted;
    } else {
      // Standing too long (turning as asked one way and then the other, on the spot), a
      // usable way is crept whatever the avoider asks.
      if (still_ticks_ < kStandingTicks && turns(omega_wanted, kStandingProbeRad))
        return DriveCommand{0.0, omega_wanted};
      const bool forward = usable(1);
      const bool back = usable(-1);
      if (forward && back)
        creep_sign_ = distance_after(1) >= distance_after(-1) ? 1 : -1;
      else
        creep_sign_ = forward ? 1 : (back ? -1 : 0);
    }
  }
  // The avoider asks for a turn on the spot that cannot be made: creeping the way whose
  // arc makes it and leaves the nearest hit farther (backing, the turn that swings the
  // front off a wall beside the robot takes the robot toward the wall; ahead, off it).
  const bool turns_here = turns(omega_wanted, kTurnProbeRad);
  std::optional<CreepArc> arc;
  if (creep_sign_ != 0 && !turns_here) {
    arc = creep_arc(creep_sign_, omega_wanted);
    if (wanted == 0 && (!arc || arc->gain_m <= 0.0) && usable(-creep_sign_)) {
      const auto other = creep_arc(-creep_sign_, omega_wanted);
      if (other && other->gain_m > 0.0) {
        creep_sign_ = -creep_sign_;
        arc = other;
      }
    }
  }
  const double v = creep_sign_ * config.creep_mps;
  // Creeping, a turn that cannot be taken is dropped, not reversed (turning against the
  // avoider while it creeps takes the robot where the avoider's turn cannot follow): on
  // the spot if it can, else on an arc as gentle as it takes.
  // Standing with no way usable, the opposite turn, or the robot could stand for ever.
  double omega = 0.0;
  if (v != 0.0) {
    if (turns_here) {
      omega = omega_wanted;
    } else if (arc) {
      omega = arc->omega_radps;
    }
  } else if (turns(-omega_wanted, kStandingProbeRad)) {
    omega = -std::copysign(config.creep_yaw_rate_radps, omega_wanted);
  }
  return DriveCommand{v, omega};
}

namespace {

/// Forward speed scaled by the free distance straight ahead in the body-wide corridor.
DriveCommand limit_straight(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                            const SpeedGuardConfig& config) {
  if (command.v_mps <= 0.0) return command;
  const double free = free_distance_ahead(pose, points, config.half_width_m);
  const double scale = std::clamp((free - config.stop_m) / (config.slow_m - config.stop_m), 0.0, 1.0);
  return {command.v_mps * scale, command.omega_radps};
}

/// The command, or a way to make its turn when the turn would swing a corner of the
/// footprint nearer a hit than the turn's margin (and nearer than it is now). Outside the
/// reflex distance the corners still sweep: a turn on the spot swings the rear corners of
/// the default robot 0.26 m about the axle, beyond the reflex's 0.23 m from the centre.
/// Dropping the turn alone leaves a robot asked to turn on the spot standing for ever;
/// instead the turn is made on the move at the reflex's creep, ahead or back (the way the
/// command drives first), on an arc as gentle as keeps the margin for a second's creep;
/// where no arc does, a straight creep the way after which the turn swings less near;
/// where neither, the command as it was.
DriveCommand keep_swing(const DriveCommand& command, const Pose2& pose, const ScanPoints& points,
                        const SpeedGuardConfig& config) {
  if (command.omega_radps == 0.0) return command;
  const BodyFootprint& body = config.body;
  const double reach_m =
      std::hypot(std::max(body.front_m - body.turn_centre_x_m, body.back_m + body.turn_centre_x_m), body.half_width_m);
  const Eigen::Vector2d axle = pose.position_m() + body.turn_centre_x_m * pose.heading();
  if (nearest_hit_distance(points, axle) > reach_m + kTurnMarginM) return command;
  const double now = footprint_clearance(pose, points, config, 0.0);
  const double keep_m = std::min(now, kTurnMarginM);
  const double turn_rad = std::copysign(kTurnProbeRad, command.omega_radps);
  const double shift_m = command.v_mps * kTurnProbeRad / std::abs(command.omega_radps);
  if (footprint_clearance(pose, points, config, turn_rad, shift_m) >= keep_m) return command;
  const int first = command.v_mps < 0.0 ? -1 : 1;
  const double omega_creep = std::clamp(command.omega_radps, -config.creep_yaw_rate_radps, config.creep_yaw_rate_radps);
  for (const int sign : {first, -first}) {
    if (const auto arc = gentlest_creep_arc(pose, points, config, sign, omega_creep, keep_m)) {
      return {sign * config.creep_mps, arc->omega_radps};
    }
  }
  std::optional<DriveCommand> creep;
  double best = -std::numeric_limits<double>::infinity();
  for (const int sign : {first, -first}) {
    if (footprint_clearance(pose, points, config, 0.0, sign * kCreepProbeM) < std::min(now, kCreepFloorM)) continue;
    const double after = footprint_clearance(pose, points, config, turn_rad, sign * kCreepProbeM);
    if (after > best) {
      best = after;
      creep = DriveCommand{sign * config.creep_mps, 0.0};
    }
  }
  return creep ? *creep : command;
}

}  // namespace

std::optional<DriveCommand> SpeedGuard::unwind(const Pose2& pose, const ScanPoints& points) {
  // Still: within a few centimetres of one spot, tick after tick.
  if ((pose.position_m() - still_at_m_).norm() < kStillM) {
    ++still_ticks_;
  } else {
    still_at_m_ = pose.position_m();
    still_ticks_ = 0;
  }
  // Confined: within a hand's breadth of one spot. Rocking to and fro between two hits
  // moves the robot more than kStillM each way, so it never counts as still, but keeps
  // it there for ever.
  if ((pose.position_m() - confined_at_m_).norm() < kConfinedM) {
    ++confined_ticks_;
  } else {
    confined_at_m_ = pose.position_m();
    confined_ticks_ = 0;
  }
  if (escape_) return escape_step(pose, points);
  if (!unwinding_) {
    const bool near = nearest_hit_distance(points, pose.position_m()) < config_.too_close_m + kUnwindClearM;
    if (near && confined_ticks_ >= kConfinedTicks) {
      // Long confined beside an obstacle: the commands remembered are the rocking, not the
      // way in, so no unwind; a way out planned from here, tried once every kConfinedTicks.
      confined_ticks_ = 0;
      still_ticks_ = 0;
      history_.clear();
      escape_ = plan_escape(pose, points, config_, config_.too_close_m + kUnwindClearM);
      if (!escape_) return std::nullopt;
      return escape_step(pose, points);
    }
    if (!near || still_ticks_ < kWedgedTicks) return std::nullopt;
    if (history_.size() < kMinUnwindTicks) {
      // No way in to go back along: a way out planned from here, tried once a wedge.
      still_ticks_ = 0;
      escape_ = plan_escape(pose, points, config_, config_.too_close_m + kUnwindClearM);
      if (!escape_) return std::nullopt;
      return escape_step(pose, points);
    }
    // Wedged: still beside an obstacle, long after creeping any usable way was tried. The
    // way the robot came in is free (it just came that way): it goes back along it, each
    // command of the last seconds negated, the latest first (the unicycle's motion run
    // backward).
    unwinding_ = history_.size();
    unwound_ticks_ = 0;
    unwind_done_ = 0.0;
  }
  const bool clear = nearest_hit_distance(points, pose.position_m()) >= config_.too_close_m + kUnwindClearM;
  // Each step back must keep the footprint off every hit (the way back is the way in only
  // as far as the robot retraces it): where it would not, the unwind ends here.
  const auto blocked = [&](const DriveCommand& back) {
    const double now = footprint_clearance(pose, points, config_, 0.0);
    return footprint_clearance(pose, points, config_, back.omega_radps * kStepS, back.v_mps * kStepS) <
           std::min(now, kUnwindFloorM);
  };
  // The command undone, slowed to the reflex's creep with its curvature kept (the same
  // path, in as many ticks as that takes).
  DriveCommand back;
  double share = 1.0;
  if (*unwinding_ > 0) {
    const DriveCommand& forward = history_[*unwinding_ - 1];
    share = std::min({1.0 - unwind_done_, config_.creep_mps / std::max(std::abs(forward.v_mps), 1e-9),
                      config_.creep_yaw_rate_radps / std::max(std::abs(forward.omega_radps), 1e-9)});
    back = {-share * forward.v_mps, -share * forward.omega_radps};
  }
  if (*unwinding_ == 0 || (clear && unwound_ticks_ >= kMinUnwindTicks) || blocked(back)) {
    unwinding_.reset();
    history_.clear();
    still_ticks_ = 0;
    unwound_ = true;
    reset();
    return std::nullopt;
  }
  // This tick undoes `share` of the command's tick.
  unwind_done_ += share;
  if (unwind_done_ >= 1.0 - 1e-9) {
    unwind_done_ = 0.0;
    --*unwinding_;
  }
  ++unwound_ticks_;
  return back;
}

/// The way out of a wedge from `pose`: the smallest turn on the spot (either way, up to
/// half a turn) after which a straight creep ahead or back, of at most kEscapeShiftMaxM,
/// brings the pose point `clear_m` from every hit, the footprint keeping kTurnMarginM
/// from the hits all the way (turn and creep alike, checked in fine steps), or as much of
/// it as the robot has where it stands (a robot already nearer than the margin could
/// otherwise never plan a way out). Empty when there is none.
std::optional<SpeedGuard::Escape> SpeedGuard::plan_escape(const Pose2& pose, const ScanPoints& points,
                                                          const SpeedGuardConfig& config, double clear_m) {
  const double keep_m = std::min(footprint_clearance(pose, points, config, 0.0), kTurnMarginM);
  const auto creep_out = [&](double turn_rad, int sign) -> std::optional<double> {
    Pose2 turned = pose;
    const double c = config.body.turn_centre_x_m;
    const Eigen::Vector2d axle = pose.position_m() + c * pose.heading();
    turned.yaw_rad = pose.yaw_rad + turn_rad;
    turned.x_m = axle.x() - c * std::cos(turned.yaw_rad);
    turned.y_m = axle.y() - c * std::sin(turned.yaw_rad);
    for (double shift = kEscapeShiftStepM; shift <= kEscapeShiftMaxM + 1e-9; shift += kEscapeShiftStepM) {
      if (footprint_clearance(turned, points, config, 0.0, sign * shift) < keep_m) return std::nullopt;
      if (nearest_hit_distance(points, turned.position_m() + sign * shift * turned.heading()) >= clear_m) return shift;
    }
    return std::nullopt;
  };
  // Each way, the turns that keep the margin from the start: a turn is tried only while
  // every step of it so far did.
  bool open[2] = {true, true};
  for (double turn = 0.0; turn <= std::numbers::pi + 1e-9; turn += kEscapeTurnStepRad) {
    for (int w = 0; w < 2; ++w) {
      const double signed_turn = w == 0 ? turn : -turn;
      if (!open[w]) continue;
      if (footprint_clearance(pose, points, config, signed_turn) < keep_m) {
        open[w] = false;
        continue;
      }
      std::optional<Escape> best;
      for (const int sign : {1, -1}) {
        const auto shift = creep_out(signed_turn, sign);
        if (shift && (!best || *shift < best->shift_m)) best = Escape{pose.yaw_rad + signed_turn, sign, *shift, keep_m};
      }
      if (best) return best;
    }
    if (!open[0] && !open[1]) break;
  }
  return std::nullopt;
}
std::optional<DriveCommand> SpeedGuard::escape_step(const Pose2& pose, const ScanPoints& points) {
  const auto end = [&]() -> std::optional<DriveCommand> {
    escape_.reset();
    history_.clear();
    still_ticks_ = 0;
    reset();
    return std::nullopt;
  };
  // The plan was checked against the hits seen when it was made; each step is checked
  // against the hits seen now, down to the creep's floor, or a centimetre below the
  // plan's margin if that is less (the robot does not follow the plan to the
  // millimetre): where it would come nearer, the way out ends there.
  const double floor_m = std::max(kUnwindFloorM, std::min(kCreepFloorM, escape_->keep_m - 0.01));
  if (!escape_->turned) {
    const double left_rad = wrap_angle(escape_->yaw_rad - pose.yaw_rad);
    if (std::abs(left_rad) > 0.5 * config_.creep_yaw_rate_radps * kStepS) {
      const double omega = std::clamp(left_rad / kStepS, -config_.creep_yaw_rate_radps, config_.creep_yaw_rate_radps);
      if (footprint_clearance(pose, points, config_, omega * kStepS) < floor_m) return end();
      return DriveCommand{0.0, omega};
    }
    escape_->turned = true;
    escape_->from_m = pose.position_m();
  }
  const double v = escape_->sign * config_.creep_mps;
  const bool clear = nearest_hit_distance(points, pose.position_m()) >= config_.too_close_m + kUnwindClearM;
  const bool done = (pose.position_m() - escape_->from_m).norm() >= escape_->shift_m + kEscapeOvershootM;
  if (clear || done || footprint_clearance(pose, points, config_, 0.0, v * kStepS) < floor_m) return end();
  return DriveCommand{v, 0.0};
}

DriveCommand SpeedGuard::remember(const DriveCommand& command) {
  // The way it came: what it gave while it moved (not while it stood turning this way and
  // that, which would crowd the way in out of the history).
  if (still_ticks_ > kStillTicksKept) return command;
  history_.push_back(command);
  if (history_.size() > kHistoryTicks) history_.pop_front();
  return command;
}

DriveCommand SpeedGuard::straight(const DriveCommand& command, const Pose2& pose, const ScanPoints& points) {
  if (const auto back = unwind(pose, points)) return *back;
  if (const auto creep = reflex(command, pose, points)) return remember(*creep);
  return remember(keep_swing(limit_straight(command, pose, points, config_), pose, points, config_));
}

DriveCommand SpeedGuard::on_arc(const DriveCommand& command, const Pose2& pose, const ScanPoints& points) {
  if (const auto back = unwind(pose, points)) return *back;
  return remember(arc_command(command, pose, points));
}

DriveCommand SpeedGuard::arc_command(const DriveCommand& command, const Pose2& pose, const ScanPoints& points) {
  const SpeedGuardConfig& config = config_;
  if (const auto creep = reflex(command, pose, points)) return *creep;
  if (command.v_mps <= 0.0) return keep_swing(command, pose, points, config);
  // Within the clearance of a hit (a gap, a corner) the corners' swing in a sharp turn
  // matters: by the free distance straight ahead, as `straight`.
  if (nearest_hit_distance(points, pose.position_m()) < config.arc_room_m) {
    return keep_swing(limit_straight(command, pose, points, config), pose, points, config);
  }
  // Free along the arc in the body-wide band, less the margin the corridor stops at.
  const geometry::Arc arc{pose.position_m(), pose.yaw_rad, command.omega_radps / command.v_mps, config.slow_m};
  const double room = free_arc_length(points, arc, config.half_width_m) - (config.stop_m - config.half_width_m);
  const double limit = std::sqrt(2.0 * config.brake_mps2 * std::max(0.0, room));
  return {std::min(command.v_mps, limit), command.omega_radps};
}

}  // namespace protean::controllers
