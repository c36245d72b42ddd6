#include "sim/sensor/range_sensor.hpp"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "controllers/core/angles.hpp"
#include "sim/world/bullet_convert.hpp"
#include "sim/world/collision_groups.hpp"

namespace protean::sim {

std::vector<double> ray_angles_rad(std::int64_t ray_count, double fov_deg) {
  const double fov_rad = controllers::deg_to_rad(fov_deg);
  std::vector<double> angles(static_cast<std::size_t>(ray_count));
  const bool full_circle = fov_deg >= 360.0;
  for (std::int64_t i = 0; i < ray_count; ++i) {
    double angle = 0.0;
    if (full_circle) {
      angle = -std::numbers::pi + fov_rad * static_cast<double>(i) / static_cast<double>(ray_count);
    } else if (ray_count > 1) {
      angle = -0.5 * fov_rad + fov_rad * static_cast<double>(i) / static_cast<double>(ray_count - 1);
    }
    angles[static_cast<std::size_t>(i)] = angle;
  }
  return angles;
}

RangeSensor::RangeSensor(const RangeSensorConfig& config, std::uint64_t noise_seed)
    : config_(config), angles_rad_(ray_angles_rad(config.ray_count, config.fov_deg)), noise_(config, noise_seed) {}

namespace {

/// A sensor ray from `from_W` along `direction_W` up to `range_m`, and the callback that
/// keeps its closest hit, filtered as a sensor ray.
struct SensorRay {
  SensorRay(const Eigen::Vector3d& from_W, const Eigen::Vector3d& direction_W, double range_m)
      : from(to_bt(from_W)), to(to_bt(from_W + range_m * direction_W)), callback(from, to) {
    callback.m_collisionFilterGroup = kGroupSensorRay;
    callback.m_collisionFilterMask = kMaskSensorRay;
    // Bullet's default ray-versus-convex test (subsimplex) can report hits on the plane of
    // a box's face beyond the box (bullet3 #4464, drake #1712; a test here shows one); the
    // GJK cast does not.
    callback.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
  }
  btVector3 from, to;
  btCollisionWorld::ClosestRayResultCallback callback;
};

}  // namespace

double RangeSensor::range_of(const btCollisionWorld::ClosestRayResultCallback& callback) const {
  if (!callback.hasHit()) return config_.max_range_m;
  return std::max(config_.min_range_m, callback.m_closestHitFraction * config_.max_range_m);
}

double RangeSensor::cast(const btCollisionWorld& world, const Eigen::Vector3d& from_W,
                         const Eigen::Vector3d& direction_W) const {
  SensorRay ray(from_W, direction_W, config_.max_range_m);
  world.rayTest(ray.from, ray.to, ray.callback);
  return range_of(ray.callback);
}

namespace {

/// Hands every broadphase proxy whose box meets the query box to a function.
template <typename Visit>
struct ProxyVisitor final : btBroadphaseAabbCallback {
  explicit ProxyVisitor(Visit visit) : visit_(std::move(visit)) {}
  bool process(const btBroadphaseProxy* proxy) override { return visit_(*proxy); }
  Visit visit_;
};

}  // namespace

void RangeSensor::collect_sectors(const btCollisionWorld& world, const Eigen::Vector3d& origin_W) {
  sectors_.clear();
  // The broadphase tree holds every object, the static scenery included (which is not in
  // the world's object list: see PhysicsWorld), and finds those near the sensor without
  // visiting the rest. Its box query is a read, although Bullet does not declare it const.
  constexpr double kPad = 1e-6;
  const double ox = origin_W.x(), oy = origin_W.y();
  const double reach = config_.max_range_m + kPad;
  const btVector3 query_min(ox - reach, oy - reach, origin_W.z() - kPad);
  const btVector3 query_max(ox + reach, oy + reach, origin_W.z() + kPad);
  ProxyVisitor visitor([&](const btBroadphaseProxy& proxy) {
    // Bullet's own filter test for a ray (group kGroupSensorRay, mask kMaskSensorRay).
    if ((proxy.m_collisionFilterGroup & kMaskSensorRay) == 0 || (kGroupSensorRay & proxy.m_collisionFilterMask) == 0) {
      return true;
    }
    // The broadphase box (already padded by Bullet's margin), a hair larger still.
    const double x0 = proxy.m_aabbMin.x() - kPad, x1 = proxy.m_aabbMax.x() + kPad;
    const double y0 = proxy.m_aabbMin.y() - kPad, y1 = proxy.m_aabbMax.y() + kPad;
    // Horizontal rays at the origin's height miss boxes above or below it.
    if (origin_W.z() < proxy.m_aabbMin.z() - kPad || origin_W.z() > proxy.m_aabbMax.z() + kPad) return true;
    const double dx = std::max({x0 - ox, 0.0, ox - x1});
    const double dy = std::max({y0 - oy, 0.0, oy - y1});
    if (dx * dx + dy * dy > config_.max_range_m * config_.max_range_m) return true;
    double centre = 0.0, low = 0.0, high = 0.0;
    if (dx == 0.0 && dy == 0.0) {
      // Inside the box (in a building's courtyard, beside a long wall): every direction.
      low = -2.0 * std::numbers::pi;
      high = 2.0 * std::numbers::pi;
    } else {
      // Seen from outside, a box subtends less than half a turn around the direction to
      // its centre; its corners bound the sector.
      centre = std::atan2(0.5 * (y0 + y1) - oy, 0.5 * (x0 + x1) - ox);
      for (const double cx : {x0, x1}) {
        for (const double cy : {y0, y1}) {
          const double relative = std::remainder(std::atan2(cy - oy, cx - ox) - centre, 2.0 * std::numbers::pi);
          low = std::min(low, relative);
          high = std::max(high, relative);
        }
      }
    }
    constexpr double kAngleMarginRad = 1e-9;
    // The object's own bounding box, in its frame (tight for a box at any yaw): what a
    // ray in the sector must pass through to hit it. Bullet's ray-versus-convex cast
    // reports a hit once the ray comes within 1 mm of the shape (btGjkConvexCast's
    // radius), so the box is grown by 2 mm, and a hair for its rounding.
    const auto* object = static_cast<const btCollisionObject*>(proxy.m_clientObject);
    Sector sector{centre + 0.5 * (low + high), 0.5 * (high - low) + kAngleMarginRad, object, {}, {}, {}};
    sector.X_local_W = object->getWorldTransform().inverse();
    object->getCollisionShape()->getAabb(btTransform::getIdentity(), sector.local_min, sector.local_max);
    constexpr double kCastRadiusM = 0.002;
    const double pad = kCastRadiusM + kPad * (1.0 + (sector.local_max - sector.local_min).length() +
                                              object->getWorldTransform().getOrigin().length());
    sector.local_min -= btVector3(pad, pad, pad);
    sector.local_max += btVector3(pad, pad, pad);
    sectors_.push_back(sector);
    return true;
  });
  const_cast<btCollisionWorld&>(world).getBroadphase()->aabbTest(query_min, query_max, visitor);
}

namespace {

/// Whether the segment from `a` to `b` meets the box [lo, hi] (slabs; touching counts).
bool segment_meets_box(const btVector3& a, const btVector3& b, const btVector3& lo, const btVector3& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = b[axis] - a[axis];
    if (d == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double near = (lo[axis] - a[axis]) / d, far = (hi[axis] - a[axis]) / d;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

void RangeSensor::candidates(double angle_W_rad, const Eigen::Vector3d& origin_W) {
  candidates_.clear();
  std::optional<btVector3> from_W, to_W;
  for (const Sector& sector : sectors_) {
    double d = angle_W_rad - sector.centre_rad;
    d -= 2.0 * std::numbers::pi * std::nearbyint(d / (2.0 * std::numbers::pi));
    if (std::abs(d) > sector.half_width_rad) continue;
    // In the sector: the ray, up to its range, must also pass through the object's box.
    if (!from_W) {
      from_W = to_bt(origin_W);
      to_W = to_bt(origin_W + config_.max_range_m * Eigen::Vector3d(std::cos(angle_W_rad), std::sin(angle_W_rad), 0.0));
    }
    if (segment_meets_box(sector.X_local_W * *from_W, sector.X_local_W * *to_W, sector.local_min, sector.local_max))
      candidates_.push_back(sector.object);
  }
}

double RangeSensor::cast_at_candidates(const Eigen::Vector3d& from_W, const Eigen::Vector3d& direction_W) const {
  // What world.rayTest does for the objects its broadphase finds on the ray, for the ones
  // that can be hit: the same narrowphase test, into the same callback. Each object's
  // hit fraction is its own (the convex cast reads nothing of the others'), so the
  // closest is the same whatever their order.
  SensorRay ray(from_W, direction_W, config_.max_range_m);
  btTransform from_X, to_X;
  from_X.setIdentity();
  from_X.setOrigin(ray.from);
  to_X.setIdentity();
  to_X.setOrigin(ray.to);
  for (const btCollisionObject* object : candidates_) {
    if (ray.callback.m_closestHitFraction == 0.0) break;  // as the broadphase stops
    btCollisionWorld::rayTestSingle(from_X, to_X, const_cast<btCollisionObject*>(object), object->getCollisionShape(),
                                    object->getWorldTransform(), ray.callback);
  }
  return range_of(ray.callback);
}

void RangeSensor::scan(const btCollisionWorld& world, const Eigen::Isometry3d& X_W_chassis, double t_s,
                       controllers::RangeScan& scan) {
  const Eigen::Vector3d origin_W = X_W_chassis * config_.mount_position_m;
  const double chassis_yaw = std::atan2(X_W_chassis.linear()(1, 0), X_W_chassis.linear()(0, 0));
  begin_scan(config_, t_s, angles_rad_.size(), scan);
  const double mount_yaw_rad = scan.mount_yaw_rad;
  const bool cull = culling_;
  if (cull) collect_sectors(world, origin_W);
  for (std::size_t i = 0; i < angles_rad_.size(); ++i) {
    // The fan stays horizontal whatever the chassis pitch: rays in the world's plane.
    const double angle_R = mount_yaw_rad + angles_rad_[i];
    const double angle_W = chassis_yaw + angle_R;
    double range = config_.max_range_m;
    if (!cull) {
      range = cast(world, origin_W, Eigen::Vector3d(std::cos(angle_W), std::sin(angle_W), 0.0));
      ++rays_cast_;
    } else {
      candidates(angle_W, origin_W);
      if (!candidates_.empty()) {
        range = cast_at_candidates(origin_W, Eigen::Vector3d(std::cos(angle_W), std::sin(angle_W), 0.0));
        ++rays_cast_;
      }
    }
    range = noise_.apply(range);
    scan.angle_rad[i] = angle_R;
    scan.range_m[i] = range;
  }
}

}  // namespace protean::sim
