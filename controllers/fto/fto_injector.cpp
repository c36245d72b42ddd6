#include "controllers/fto/fto_injector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/geometry/ray_cast.hpp"

namespace protean::controllers {

FtoInjector::FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m, std::uint64_t seed)
    : config_(config), speed_mps_(speed_mps), corridor_half_width_m_(corridor_half_width_m) {
  if (!config_.enabled) return;
  if (config_.source == FtoSourceKind::scripted) {
    std::stable_sort(config_.scripted.begin(), config_.scripted.end(),
                     [](const ScriptedFtoConfig& a, const ScriptedFtoConfig& b) { return a.start_s < b.start_s; });
    double previous_end = 0.0;
    for (std::size_t i = 0; i < config_.scripted.size(); ++i) {
      const auto& s = config_.scripted[i];
      FtoRecord record;
      record.index = static_cast<std::int64_t>(i + 1);
      record.t_s = s.start_s - previous_end;
      record.t_a = s.active_s;
      record.tau_s = s.start_s;
      record.polygon_m = s.polygon_m;
      Eigen::Vector2d lo = s.polygon_m.front();
      Eigen::Vector2d hi = lo;
      for (const auto& p : s.polygon_m) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      record.a_m = lo;
      record.b_m = hi;
      previous_end = s.start_s + s.active_s;
      records_.push_back(std::move(record));
    }
    return;
  }
  schedule_.emplace(make_fto_source(config_, seed));
}

int FtoInjector::dodge_side(const ScheduledFto& fto) const {
  if (config_.placement == FtoPlacement::offset) return static_cast<int>(fto.times.side);
  switch (config_.tie_rule) {
    case FtoTieRule::source: return static_cast<int>(fto.times.side);
    case FtoTieRule::left: return 1;
    case FtoTieRule::right: return -1;
    case FtoTieRule::alternate: return fto.index % 2 == 1 ? 1 : -1;
  }
  return 1;
}

void FtoInjector::place(const ScheduledFto& fto, const FilterContext& context, double max_range_m) {
  const Eigen::Vector2d heading = context.pose.heading();
  const Eigen::Vector2d left(-heading.y(), heading.x());
  const int side = dodge_side(fto);
  // Centred on the heading, where an obstacle enters the field of view; nudged away from
  // the chosen side, so that end is the nearer one when both are in view, and turned so
  // that end is farther ahead: a segment longer than the sensor sees shows the avoider
  // only where it leaves the range circle, and of those two ends the one farther ahead is
  // the nearer to the goal (TangentBug's heuristic), whatever the nudge.
  const Eigen::Vector2d centre = context.pose.position_m() + config_.appear_distance_m.value_or(max_range_m) * heading -
                                 side * config_.side_offset_m * left;
  const double tilt_rad = config_.tie_tilt_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d along = std::cos(tilt_rad) * left + side * std::sin(tilt_rad) * heading;  // a -> b
  const double half_length = speed_mps_ * fto.times.t_a;  // l / 2 = v t_a
  FtoRecord record;
  record.index = fto.index;
  record.t_s = fto.times.t_s;
  record.t_a = fto.times.t_a;
  record.tau_s = fto.tau_s;
  record.placed_s = context.t_s;
  record.side = side;
  record.a_m = centre - half_length * along;
  record.b_m = centre + half_length * along;
  record.polygon_m = geometry::thin_rectangle(record.a_m, record.b_m, config_.thickness_m);
  records_.push_back(std::move(record));
  active_record_ = records_.size() - 1;
  placed_from_m_ = context.pose.position_m();
}

void FtoInjector::carry_along(FtoRecord& record, const FilterContext& context) {
  // Translated with the robot since it appeared, its orientation kept: turning does not
  // turn it (a segment that turned with the robot would stay ahead whatever it did).
  const Eigen::Vector2d moved = context.pose.position_m() - placed_from_m_;
  record.polygon_m = geometry::thin_rectangle(record.a_m + moved, record.b_m + moved, config_.thickness_m);
}

void FtoInjector::inject(FtoRecord& record, const FilterContext& context, RangeScan& scan) {
  const double c = std::cos(context.pose.yaw_rad);
  const double s = std::sin(context.pose.yaw_rad);
  const Eigen::Vector2d origin = context.pose.position_m() +
                                 Eigen::Vector2d(c * scan.origin_R.x() - s * scan.origin_R.y(),
                                                 s * scan.origin_R.x() + c * scan.origin_R.y());
  const Eigen::Vector2d to_goal = context.goal_m - context.pose.position_m();
  const double goal_distance = to_goal.norm();
  const Eigen::Vector2d goal_dir = goal_distance > 0 ? Eigen::Vector2d(to_goal / goal_distance) : Eigen::Vector2d(1, 0);
  bool in_the_way = false;
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double angle = context.pose.yaw_rad + scan.angle_rad[i];
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const double fictive = geometry::ray_polygon_distance(origin, direction, record.polygon_m, scan.max_range_m);
    if (fictive < scan.range_m[i]) {
      scan.range_m[i] = std::max(scan.min_range_m, fictive);
      if (fictive < scan.max_range_m) {
        const Eigen::Vector2d p = origin + fictive * direction - context.pose.position_m();
        const double along = p.dot(goal_dir);
        const double lateral = std::abs(p.x() * goal_dir.y() - p.y() * goal_dir.x());
        in_the_way = in_the_way || (along > 0.0 && along < goal_distance && lateral < corridor_half_width_m_);
      }
    }
  }
  record.in_way = record.in_way || in_the_way;
}

void FtoInjector::apply(const FilterContext& context, RangeScan& scan) {
  if (!config_.enabled) return;
  if (schedule_) {
    const FtoSchedule::Change change = schedule_->update(context.t_s);
    if (change.vanished) active_record_.reset();
    if (change.appeared) place(*change.appeared, context, scan.max_range_m);
    if (active_record_) {
      if (config_.frame == FtoFrame::robot) carry_along(records_[*active_record_], context);
      inject(records_[*active_record_], context, scan);
    }
    return;
  }
  scripted_active_.clear();
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const FtoRecord& r = records_[i];
    if (context.t_s >= r.tau_s && context.t_s < r.tau_s + r.t_a) scripted_active_.push_back(i);
  }
  for (const std::size_t i : scripted_active_) {
    if (records_[i].placed_s == 0.0) records_[i].placed_s = context.t_s;
    inject(records_[i], context, scan);
  }
}

std::optional<std::int64_t> FtoInjector::active_index() const {
  if (active_record_) return records_[*active_record_].index;
  if (!scripted_active_.empty()) return records_[scripted_active_.back()].index;
  return std::nullopt;
}

void FtoInjector::mark_active_avoided() {
  if (active_record_) records_[*active_record_].avoided = true;
  for (const std::size_t i : scripted_active_) records_[i].avoided = true;
}

std::vector<const FtoRecord*> FtoInjector::active() const {
  std::vector<const FtoRecord*> result;
  if (active_record_) result.push_back(&records_[*active_record_]);
  for (const std::size_t i : scripted_active_) result.push_back(&records_[i]);
  return result;
}

}  // namespace protean::controllers
