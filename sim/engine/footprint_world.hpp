#pragma once
// The kinematic engine's world: every solid obstacle (and wall) as its outline on the
// ground with the heights it fills. Horizontal rays meet the outlines' edges; the robot's
// footprint touches an obstacle when the two outlines overlap.
//
// Boxes and prisms are exact; a mesh is the convex hull of its vertices seen from above
// (a concave building is drawn and sensed as its hull). A ray sees an obstacle when the
// ray's height lies within the obstacle's heights, as Bullet's horizontal rays do.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/world/world_config.hpp"

namespace protean::sim {

class FootprintWorld {
 public:
  explicit FootprintWorld(const std::vector<ObstacleConfig>& solids);

  /// Distance along the unit `direction_W` from `origin_W` (at height `height_m`) to the
  /// first obstacle edge, or `max_range_m`. An origin inside an outline reads 0.
  double cast(const Eigen::Vector2d& origin_W, const Eigen::Vector2d& direction_W, double height_m,
              double max_range_m) const;
  /// A scan: `range_m[i]` is cast(origin_W, directions_W[i], height_m, max_range_m) for
  /// every i, bit for bit. The outlines out of reach of the origin are set aside once for
  /// the whole scan rather than once a ray, into a list the world keeps: one thread at a
  /// time (each engine has its own world).
  void cast_scan(const Eigen::Vector2d& origin_W, std::span<const Eigen::Vector2d> directions_W, double height_m,
                 double max_range_m, std::span<double> range_m) const;

  /// Whether the convex polygon `body_W` overlaps an obstacle outline.
  bool overlaps(std::span<const Eigen::Vector2d> body_W) const;
  /// The distance from the convex polygon `body_W` to the nearest outline: 0 when they
  /// overlap, `cap_m` when none lies nearer than that.
  double distance_m(std::span<const Eigen::Vector2d> body_W, double cap_m) const;

  std::size_t size() const { return outlines_.size() + movers_.size(); }

  /// Outlines that move (a team's other robots): each a convex polygon with the heights
  /// it fills, in place of the last ones set, seen by cast, overlaps and distance_m after
  /// the static outlines.
  struct Mover {
    std::vector<Eigen::Vector2d> polygon_m;
    double bottom_m = 0.0;
    double top_m = 0.0;
  };
  void set_movers(std::span<const Mover> movers);
  /// Whether the convex polygon `body_W` overlaps any of `movers` (bodies alone, no world).
  static bool overlaps_any(std::span<const Mover> movers, std::span<const Eigen::Vector2d> body_W);

 private:
  struct Outline {
    bool overlaps(std::span<const Eigen::Vector2d> body_W) const;
    void bound();  ///< sets the bounding box from the polygon
    std::vector<Eigen::Vector2d> polygon_m;
    Eigen::Vector2d min_m, max_m;  ///< bounding box
    double bottom_m = 0.0, top_m = 0.0;
  };
  static Outline outline_of(std::vector<Eigen::Vector2d> polygon_m, double bottom_m, double top_m);
  /// The nearest edge of `candidates` along a ray (cast's loop, over the outlines given).
  static double nearest(std::span<const Outline* const> candidates, const Eigen::Vector2d& origin_W,
                        const Eigen::Vector2d& direction_W, double max_range_m);
  /// The outlines that can be met within `max_range_m` of `origin_W` at `height_m`, in
  /// cast's order (the static ones, then the movers), into `out`.
  void reachable(const Eigen::Vector2d& origin_W, double height_m, double max_range_m,
                 std::vector<const Outline*>& out) const;
  std::vector<Outline> outlines_;
  std::vector<Outline> movers_;
  mutable std::vector<const Outline*> candidates_;  ///< scratch of cast_scan
};

}  // namespace protean::sim
