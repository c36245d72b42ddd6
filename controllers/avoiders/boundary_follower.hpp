#pragma once
// Following an obstacle's boundary at a set distance, obstacle on a chosen side: the
// shared behaviour of TangentBug, Bug0 and Bug2.
//
// The follower remembers the boundary point it followed a tick ago, so that it can tell
// two things apart without being told which obstacles are fictive (it sees rays):
//   * the wall ended here (a convex corner, a thin wall's tip): the point stays in view,
//     or is out of range, and the robot keeps going round it, obstacle on the same side;
//   * the obstacle vanished (an FTO that ended): the rays now see through the place where
//     the boundary was a tick ago. Following ends, unless part of a compound obstacle is
//     left beside the robot (the real wall an FTO stood against): that is followed on.

#include <cstddef>
#include <optional>
#include <vector>

#include "controllers/avoiders/go_to_goal.hpp"
#include "controllers/avoiders/scan_geometry.hpp"
#include "controllers/mission/workspace.hpp"

namespace protean::controllers {

struct BoundaryFollowerConfig {
  double clearance_m = 0.3;  ///< distance kept from the boundary (from the robot's centre)
  double follow_gain = 2.0;  ///< heading correction per metre of distance error (rad/m)
  GoToGoalConfig steering;   ///< speed and yaw-rate law
  /// The workspace's border, never followed: hits on it keep the robot's paths clear but
  /// are not the boundary followed (the border is not gone round). Empty: no border known.
  std::optional<Workspace> border;
  double body_radius_m() const { return kBodyShare * clearance_m; }
  /// Share of the clearance the robot's body takes (the rest is margin).
  static constexpr double kBodyShare = 0.7;
};

/// One tick of boundary following.
struct FollowStep {
  DriveCommand command;
  Eigen::Vector2d boundary_m{0, 0};  ///< the followed boundary point (world frame)
  std::optional<std::size_t> ray;    ///< the ray that sees it; empty when it is out of view (remembered)
  bool corner = false;               ///< going round a convex corner or a wall's end
  bool vanished = false;             ///< the boundary followed a tick ago vanished; this is what is left
  bool swept = false;                ///< a turn at speed whose whole arc was checked clear: brake only on that arc
};

class BoundaryFollower {
 public:
  explicit BoundaryFollower(BoundaryFollowerConfig config) : config_(config) {}

  /// Forgets the followed boundary: the next step follows whatever is nearest on the side.
  void reset() {
    boundary_m_.reset();
    escaping_ = false;
  }

  /// A command that keeps the followed boundary on `obstacle_side` (+1 left, -1 right) at
  /// the clearance. The boundary is the nearest sensed point on that side (or ahead);
  /// when none is sensed, the remembered point (the robot turns round a wall's end).
  /// The heading is the boundary's tangent, corrected toward the clearance, with a
  /// feed-forward turn rate on convex boundaries. The arc that command drives must keep
  /// 0.8 x the clearance from every hit for 0.15 m; in a concave corner (that arc blocked)
  /// the heading turns away from the obstacle until the way is free for 0.4 m; and the
  /// yaw rate nearest the wanted one whose arc is free is driven (round a wall's end beside
  /// another obstacle the robot turns tighter).
  /// Empty when the boundary followed a tick ago has vanished with nothing left beside the
  /// robot, or nothing was ever sensed.
  std::optional<FollowStep> step(const Pose2& pose, const ScanPoints& points, int obstacle_side);

  /// The boundary point followed at the last step, if any.
  const std::optional<Eigen::Vector2d>& boundary_m() const { return boundary_m_; }

 private:
  /// The point to follow this tick: a ray's hit, or (no ray) the point remembered from
  /// the last tick; none when following ends.
  struct Choice {
    std::optional<std::size_t> ray;
  };
  std::optional<Choice> choose_boundary(const Pose2& pose, const ScanPoints& points, int obstacle_side,
                                        bool vanished) const;
  /// Heading control toward `heading`, with a feed-forward yaw rate scaled by the speed;
  /// a swept turn (`swept` set) when far off with room all round.
  DriveCommand steer(const Pose2& pose, const ScanPoints& points, double heading, double feed_forward_per_m,
                     double nearest_m, bool& swept) const;
  /// The clearance the robot's path must keep from every hit: 0.8 x the clearance, or
  /// less when the robot is already nearer than that (then a path that comes no nearer).
  double required_clearance_m(const ScanPoints& points, const Eigen::Vector2d& x) const;
  /// How far the arc `command` drives stays `required_m` clear of every hit (up to 0.4 m).
  double free_length(const Pose2& pose, const ScanPoints& points, const DriveCommand& command, double required_m) const;
  /// Whether `command` moves the robot: its arc is free for 0.15 m and the speed guard
  /// would not stop it.
  bool moves(const Pose2& pose, const ScanPoints& points, const DriveCommand& command, double required_m) const;
  /// `wanted` if its arc is free for 0.15 m (room to stop or to turn at the next tick);
  /// else the yaw rate nearest the wanted one whose arc is, at the same speed; else a turn
  /// on the spot away from the obstacle.
  DriveCommand safe_command(const Pose2& pose, const ScanPoints& points, const DriveCommand& wanted, int obstacle_side,
                            double required_m) const;

  BoundaryFollowerConfig config_;
  std::optional<Eigen::Vector2d> boundary_m_;
  bool escaping_ = false;  ///< hemmed in: turning away on the spot until the way ahead is free
};

/// True when the rays see through `point_m`: it lies well inside the sensor's range, no
/// hit is near it, and the rays passing near it read beyond it. (An obstacle that was
/// there has vanished; an occluded or out-of-range point is not seen through.)
bool seen_through(const ScanPoints& points, const Eigen::Vector2d& point_m);

/// The rays of the obstacle that ray `ray` sees: the run of neighbouring hit rays without
/// a range jump above `jump_m`.
std::vector<std::size_t> obstacle_rays(const ScanPoints& points, std::size_t ray, double jump_m);

/// The closest distance to `goal_m` among the hits of the obstacle that ray `ray` sees:
/// the run of neighbouring hit rays without a range jump above `jump_m`.
double obstacle_closest_distance(const ScanPoints& points, std::size_t ray, double jump_m,
                                 const Eigen::Vector2d& goal_m);

}  // namespace protean::controllers
