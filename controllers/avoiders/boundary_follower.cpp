#include "controllers/avoiders/boundary_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "controllers/avoiders/speed_guard.hpp"

namespace protean::controllers {

namespace {
constexpr double kNearPointM = 0.06;  ///< a hit this near the remembered point: the boundary is still there
constexpr double kAheadM = 0.03;      ///< boundary further ahead than this: the wall goes on
constexpr double kMaxCorrectionRad = std::numbers::pi / 3;
constexpr double kArcLookaheadM = 0.4;      ///< how far along each candidate arc is checked (m)
constexpr double kMinFreeM = 0.15;          ///< an arc must be free this far: room to stop or turn next tick (m)
constexpr double kGuardMarginM = 0.05;      ///< free beyond the speed guard's stop distance: not a crawl (m)
constexpr double kArcClearanceShare = 0.8;  ///< an arc must keep this share of the clearance from every hit
constexpr int kArcFan = 24;                 ///< candidate yaw rates between the limits
constexpr double kTurnInPlaceRad = 0.8;     ///< following: above this heading error, turn on the spot...
constexpr double kSweptTurnRad = 0.3;       ///< ...unless a swept turn is clear; tried above this error
constexpr double kSweptLagShare = 0.7;      ///< a swept turn is checked clear also at this share of its yaw rate
constexpr double kTrackM = 0.1;             ///< the followed point moves less than this between ticks
constexpr double kGapM = 0.02;              ///< another obstacle this much nearer takes over
constexpr double kReattachM = 0.15;         ///< after a vanish, what is left within clearance + this is followed

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Visits the rays of the obstacle seen by `ray`: neighbours that hit without a jump.
template <class Visit>
void for_each_on_obstacle(const ScanPoints& points, std::size_t ray, double jump_m, Visit&& visit) {
  const std::size_t n = points.point_W.size();
  visit(ray);
  for (const int direction : {+1, -1}) {
    std::size_t previous = ray;
    for (std::size_t steps = 1; steps < n; ++steps) {
      const bool wraps = direction > 0 ? previous + 1 == n : previous == 0;
      if (wraps && !points.full_circle) break;
      const std::size_t next = direction > 0 ? (previous + 1) % n : (previous + n - 1) % n;
      if (next == ray || !points.hit[next] || std::abs(points.range_m[next] - points.range_m[previous]) > jump_m) break;
      visit(next);
      previous = next;
    }
  }
}

}  // namespace

double BoundaryFollower::required_clearance_m(const ScanPoints& points, const Eigen::Vector2d& x) const {
  // Already nearer than the clearance asks (squeezed, or something appeared close): arcs
  // that come no nearer are clear.
  return std::min(kArcClearanceShare * config_.clearance_m, nearest_hit_distance(points, x) - 0.01);
}

double BoundaryFollower::free_length(const Pose2& pose, const ScanPoints& points, const DriveCommand& command,
                                     double required_m) const {
  const double curvature = command.v_mps > 0.0 ? command.omega_radps / command.v_mps : 0.0;
  return free_arc_length(points, {pose.position_m(), pose.yaw_rad, curvature, kArcLookaheadM}, required_m);
}

bool BoundaryFollower::moves(const Pose2& pose, const ScanPoints& points, const DriveCommand& command,
                             double required_m) const {
  // The speed guard downstream stops for anything straight ahead: an arc it would stop on
  // does not move the robot.
  const SpeedGuardConfig guard = speed_guard_for(config_.clearance_m);
  return free_length(pose, points, command, required_m) >= kMinFreeM &&
         free_distance_ahead(pose, points, guard.half_width_m) > guard.stop_m + kGuardMarginM;
}

DriveCommand BoundaryFollower::safe_command(const Pose2& pose, const ScanPoints& points, const DriveCommand& wanted,
                                            int obstacle_side, double required_m) const {
  if (wanted.v_mps <= 0.0 || moves(pose, points, wanted, required_m)) return wanted;
  const double max_rate = config_.steering.max_yaw_rate_radps;
  std::optional<double> best;
  for (int k = 0; k <= kArcFan; ++k) {
    const double rate = max_rate * (2.0 * k / kArcFan - 1.0);
    if ((!best || std::abs(rate - wanted.omega_radps) < std::abs(*best - wanted.omega_radps)) &&
        moves(pose, points, {wanted.v_mps, rate}, required_m)) {
      best = rate;
    }
  }
  if (best) return {wanted.v_mps, *best};
  // Nothing clear ahead: turn away from the obstacle on the spot.
  return {0.0, -obstacle_side * max_rate};
}

bool seen_through(const ScanPoints& points, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d r = point_m - points.origin_W;
  const double distance = r.norm();
  if (distance < 1e-6 || distance > points.max_range_m - kNearPointM) return false;
  bool looked = false;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (points.hit[i] && (points.point_W[i] - point_m).norm() < kNearPointM) return false;
    const double along = r.dot(points.dir_W[i]);
    if (along <= 0.0 || std::abs(cross(points.dir_W[i], r)) > kNearPointM) continue;
    if (points.hit[i] && points.range_m[i] < along + kNearPointM) return false;  // occluded
    looked = true;
  }
  return looked;
}

double obstacle_closest_distance(const ScanPoints& points, std::size_t ray, double jump_m,
                                 const Eigen::Vector2d& goal_m) {
  double best = std::numeric_limits<double>::infinity();
  for_each_on_obstacle(points, ray, jump_m,
                       [&](std::size_t i) { best = std::min(best, (points.point_W[i] - goal_m).norm()); });
  return best;
}

std::vector<std::size_t> obstacle_rays(const ScanPoints& points, std::size_t ray, double jump_m) {
  std::vector<std::size_t> rays;
  for_each_on_obstacle(points, ray, jump_m, [&](std::size_t i) { rays.push_back(i); });
  return rays;
}

namespace {

/// The boundary's radius of curvature ahead of the followed point `boundary_m`, from the
/// hit furthest ahead on the same obstacle (a circle tangent at the followed point through
/// it); none ahead: a corner or a wall's end, radius 0.
double radius_ahead_m(const ScanPoints& points, std::size_t ray, const Eigen::Vector2d& boundary_m,
                      const Eigen::Vector2d& travel, const Eigen::Vector2d& toward) {
  double radius_m = 0.0;
  double furthest = kAheadM;
  bool ahead = false;
  for_each_on_obstacle(points, ray, kObstacleJumpM, [&](std::size_t i) {
    const Eigen::Vector2d h = points.point_W[i] - boundary_m;
    const double a = h.dot(travel);
    if (a <= furthest) return;
    furthest = a;
    ahead = true;
    const double b = h.dot(toward);  // > 0: the boundary curves away, round the obstacle
    radius_m = b > 1e-9 ? (a * a + b * b) / (2.0 * b) : std::numeric_limits<double>::infinity();
  });
  return ahead ? radius_m : 0.0;
}

}  // namespace

std::optional<BoundaryFollower::Choice> BoundaryFollower::choose_boundary(const Pose2& pose, const ScanPoints& points,
                                                                          int obstacle_side, bool vanished) const {
  const Eigen::Vector2d x = pose.position_m();
  auto on_side = [&](std::size_t i) {
    const Eigen::Vector2d r = points.point_W[i] - x;
    const double relative = wrap_angle(std::atan2(r.y(), r.x()) - pose.yaw_rad);
    // The followed side, and what is ahead: an obstacle in front matters to both sides.
    return obstacle_side * relative >= -std::numbers::pi / 4;
  };
  auto distance_to = [&](std::size_t i) { return (points.point_W[i] - x).norm(); };
  auto followable = [&](std::size_t i) {
    return points.hit[i] && (!config_.border || !on_border(*config_.border, points.point_W[i]));
  };
  // The nearest hit on the side, of any obstacle.
  std::optional<std::size_t> nearest;
  for (std::size_t i = 0; i < points.point_W.size(); ++i) {
    if (followable(i) && on_side(i) && (!nearest || distance_to(i) < distance_to(*nearest))) nearest = i;
  }
  if (vanished) {
    // Part of a compound obstacle vanished (an FTO against a wall): follow what is left
    // beside the robot; if nothing is, following ends.
    if (!nearest || distance_to(*nearest) > config_.clearance_m + kReattachM) return std::nullopt;
  }
  // The followed obstacle: the one whose hits include the point followed a tick ago. It
  // is kept while in view, so that the robot goes round its end rather than over to
  // another obstacle across a gap it could pass.
  std::optional<std::size_t> tracked;
  if (boundary_m_) {
    std::optional<std::size_t> seed;
    double seed_distance = kTrackM;
    for (std::size_t i = 0; i < points.point_W.size(); ++i) {
      const double d = (points.point_W[i] - *boundary_m_).norm();
      if (followable(i) && d < seed_distance) {
        seed = i;
        seed_distance = d;
      }
    }
    if (seed) {
      for_each_on_obstacle(points, *seed, kObstacleJumpM, [&](std::size_t i) {
        if (followable(i) && on_side(i) && (!tracked || distance_to(i) < distance_to(*tracked))) tracked = i;
      });
    }
  }
  // Another obstacle nearer than the clearance closes the gap to the followed one: the
  // two are one boundary for this robot.
  const bool gap_closed = nearest && distance_to(*nearest) < config_.clearance_m &&
                          (!tracked || distance_to(*nearest) < distance_to(*tracked) - kGapM);
  std::optional<std::size_t> chosen = gap_closed ? nearest : tracked;
  const bool remembered = !chosen && boundary_m_ && (*boundary_m_ - x).norm() < points.max_range_m + kTrackM;
  if (!chosen && !remembered) chosen = nearest;
  if (!chosen && !remembered) return std::nullopt;
  return Choice{chosen};
}

DriveCommand BoundaryFollower::steer(const Pose2& pose, const ScanPoints& points, double heading,
                                     double feed_forward_per_m, double nearest_m, bool& swept) const {
  const GoToGoalConfig& steering = config_.steering;
  const double error = wrap_angle(heading - pose.yaw_rad);
  DriveCommand command;
  swept = false;
  if (std::abs(error) >= kSweptTurnRad && nearest_m >= config_.clearance_m) {
    // Far off, with room all round: a swept turn, at the fastest speed whose arc through
    // the whole heading error (and room to stop beyond) keeps the clearance share from
    // every hit. (Already within the clearance, in a corner or a gap, the turn is
    // careful: slow, or on the spot.)
    for (const double share : {1.0, 0.5}) {
      const DriveCommand turn{share * steering.cruise_speed_mps, std::copysign(steering.max_yaw_rate_radps, error)};
      const double arc_m = turn.v_mps / std::abs(turn.omega_radps) * std::abs(error);
      const double needed_m = std::min(arc_m + kMinFreeM, kArcLookaheadM);
      // The whole clearance (not the share a careful turn may use: a swept turn must not
      // carry the robot into a pocket it cannot keep its clearance in), and on the wider
      // arc of a turn that lags the command too.
      const DriveCommand lagging{turn.v_mps, kSweptLagShare * turn.omega_radps};
      if (free_length(pose, points, turn, config_.clearance_m) >= needed_m &&
          free_length(pose, points, lagging, config_.clearance_m) >= needed_m) {
        swept = true;
        return turn;
      }
    }
  }
  // Slower the more the heading is off (a boundary is hugged, not swept past); on the
  // spot when far off with no clear arc (a wall just ahead, a concave corner).
  if (std::abs(error) < kTurnInPlaceRad) command.v_mps = steering.cruise_speed_mps * std::cos(error) * std::cos(error);
  command.omega_radps = std::clamp(feed_forward_per_m * command.v_mps + steering.heading_gain * error,
                                   -steering.max_yaw_rate_radps, steering.max_yaw_rate_radps);
  return command;
}

std::optional<FollowStep> BoundaryFollower::step(const Pose2& pose, const ScanPoints& points, int obstacle_side) {
  const Eigen::Vector2d x = pose.position_m();
  const bool vanished = boundary_m_ && seen_through(points, *boundary_m_);
  if (vanished) boundary_m_.reset();
  const std::optional<Choice> choice = choose_boundary(pose, points, obstacle_side, vanished);
  if (!choice) return std::nullopt;
  FollowStep result;
  result.vanished = vanished;
  result.ray = choice->ray;
  result.boundary_m = choice->ray ? points.point_W[*choice->ray] : *boundary_m_;
  boundary_m_ = result.boundary_m;

  const Eigen::Vector2d r = result.boundary_m - x;
  const double d = std::max(r.norm(), 1e-6);
  const Eigen::Vector2d toward = r / d;
  const Eigen::Vector2d travel =
      obstacle_side > 0 ? Eigen::Vector2d(toward.y(), -toward.x()) : Eigen::Vector2d(-toward.y(), toward.x());
  const double radius_m = choice->ray ? radius_ahead_m(points, *choice->ray, result.boundary_m, travel, toward) : 0.0;
  result.corner = radius_m < config_.clearance_m;

  const double correction =
      std::clamp(config_.follow_gain * (d - config_.clearance_m), -kMaxCorrectionRad, kMaxCorrectionRad);
  const double tangent = std::atan2(travel.y(), travel.x()) + obstacle_side * correction;
  const double required_m = required_clearance_m(points, x);
  const double nearest_m = nearest_hit_distance(points, x);
  // Round a convex boundary the path is an arc of radius (boundary radius + distance):
  // turn at the rate that arc needs, or the robot drifts out of range of a wall's end.
  const double curvature = std::isfinite(radius_m) ? obstacle_side / (radius_m + d) : 0.0;
  auto free_along = [&](double heading) {
    return free_arc_length(points, {x, heading, 0.0, kArcLookaheadM}, required_m);
  };
  DriveCommand command = steer(pose, points, tangent, curvature, nearest_m, result.swept);
  // The way on is free if the tangent is free straight ahead for the look-ahead, or the
  // arc the command drives is (round a wall's end the straight way may run into the
  // next obstacle while the arc clears it).
  const bool way_on = free_along(tangent) >= kArcLookaheadM ||
                      (command.v_mps > 0.0 && free_length(pose, points, command, required_m) >= kArcLookaheadM);
  if (!way_on) {
    // Something ahead (a concave corner): turn away from the obstacle until the way is free.
    for (int k = 1; k < 72; ++k) {
      const double candidate = tangent - obstacle_side * k * std::numbers::pi / 36;
      if (free_along(candidate) >= kArcLookaheadM) {
        command = steer(pose, points, candidate, 0.0, nearest_m, result.swept);
        break;
      }
    }
  }
  if (escaping_) {
    // Hemmed in a tick ago: keep turning away on the spot until the way ahead is free,
    // rather than turning back in as soon as some arc is free for a moment.
    if (free_along(pose.yaw_rad) >= kArcLookaheadM) {
      escaping_ = false;
    } else {
      result.command = {0.0, -obstacle_side * config_.steering.max_yaw_rate_radps};
      result.swept = false;
      return result;
    }
  }
  result.command = result.swept ? command : safe_command(pose, points, command, obstacle_side, required_m);
  escaping_ = result.command.v_mps <= 0.0 && command.v_mps > 0.0;
  return result;
}

}  // namespace protean::controllers
