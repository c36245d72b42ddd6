#include "controllers/fto/fto_injector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "controllers/core/angles.hpp"
#include "controllers/geometry/ray_cast.hpp"

namespace protean::controllers {

FtoInjector::FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m, std::uint64_t seed,
                         const DodgeRoom& room)
    : config_(config), speed_mps_(speed_mps), corridor_half_width_m_(corridor_half_width_m), room_(room) {
  if (!config_.enabled) return;
  if (config_.source == FtoSourceKind::scripted) {
    std::stable_sort(config_.scripted.begin(), config_.scripted.end(),
                     [](const ScriptedFtoConfig& a, const ScriptedFtoConfig& b) { return a.start_s < b.start_s; });
    double previous_end = 0.0;
    for (std::size_t i = 0; i < config_.scripted.size(); ++i) {
      const auto& s = config_.scripted[i];
      FtoRecord record;
      record.index = static_cast<std::int64_t>(i + 1);
      record.draw = record.index;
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

FtoInjector::FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m,
                         std::unique_ptr<FtoSource> source, const DodgeRoom& room)
    : config_(config), speed_mps_(speed_mps), corridor_half_width_m_(corridor_half_width_m), room_(room) {
  if (config_.source == FtoSourceKind::scripted) throw std::invalid_argument("a scripted FTO list has no source");
  if (!source) throw std::invalid_argument("an FTO source is needed");
  if (config_.enabled) schedule_.emplace(std::move(source));
}

DodgeSide FtoInjector::dodge_side(const ScheduledFto& fto) const {
  if (config_.placement == FtoPlacement::offset) return fto.times.side;
  switch (config_.tie_rule) {
    case FtoTieRule::source:
      return fto.times.side;
    case FtoTieRule::left:
      return DodgeSide::left;
    case FtoTieRule::right:
      return DodgeSide::right;
    case FtoTieRule::alternate:
      return fto.index % 2 == 1 ? DodgeSide::left : DodgeSide::right;
  }
  return DodgeSide::left;
}

namespace {

constexpr double kRunOutM = 0.5;  ///< past the end, the path is kept clear this far on (m)
constexpr int kLengthSteps = 8;   ///< shorter dodges tried in this many steps

/// The segment of an FTO dodged on `side` (+1 left): its centre and its direction a -> b.
struct SegmentFrame {
  Eigen::Vector2d centre_m;
  Eigen::Vector2d along;
};

SegmentFrame segment_frame(const FtoConfig& config, const Pose2& pose, double appear_m, DodgeSide side) {
  const Eigen::Vector2d heading = pose.heading();
  const Eigen::Vector2d left(-heading.y(), heading.x());
  // Centred on the heading, where an obstacle enters the field of view; nudged away from
  // the chosen side, so that end is the nearer one when both are in view, and turned so
  // that end is farther ahead: a segment longer than the sensor sees shows the avoider
  // only where it leaves the range circle, and of those two ends the one farther ahead is
  // the nearer to the goal (TangentBug's heuristic), whatever the nudge.
  const double tilt_rad = deg_to_rad(config.tie_tilt_deg);
  return {pose.position_m() + appear_m * heading - sign_of(side) * config.side_offset_m * left,
          std::cos(tilt_rad) * left + sign_of(side) * std::sin(tilt_rad) * heading};
}

}  // namespace

double FtoInjector::room_m(DodgeSide side, const FilterContext& context, double appear_m, double wanted_m) const {
  // The chosen end is centre + side h along; the avoider passes it at the aim point, the
  // clearance beyond it. That point must keep the clearance and the margin from the
  // border, and the path round the end (from the robot to the aim point, and on past it)
  // from every real obstacle sensed so far.
  const SegmentFrame frame = segment_frame(config_, context.pose, appear_m, side);
  const Eigen::Vector2d outward = sign_of(side) * frame.along;
  const double keep_m = room_.clearance_m + config_.dodge_margin_m;
  const Eigen::Vector2d first_aim_m = frame.centre_m + room_.clearance_m * outward;  // at h = 0
  const double border_m = room_.workspace ? reach_inside_m(*room_.workspace, first_aim_m, outward, keep_m)
                                          : std::numeric_limits<double>::infinity();
  const double longest_m = std::min(border_m, wanted_m);
  if (config_.dodge_room != FtoDodgeRoom::border_and_sensed || longest_m < 0.0) return longest_m;
  const auto clear = [&](double h) {
    const Eigen::Vector2d aim_m = first_aim_m + h * outward;
    return !sensed_.near_segment(context.pose.position_m(), aim_m, keep_m) &&
           !sensed_.near_segment(aim_m, aim_m + kRunOutM * context.pose.heading(), keep_m);
  };
  // The longest clear one of the lengths tried: the longest the border allows, then
  // shorter by eighths.
  for (int k = 0; k <= kLengthSteps; ++k) {
    const double h = longest_m * (1.0 - static_cast<double>(k) / kLengthSteps);
    if (clear(h)) return h;
  }
  return -1.0;
}

std::optional<FtoInjector::Dodge> FtoInjector::fit_inside(const Dodge& drawn, const FilterContext& context,
                                                          double appear_m) const {
  if (config_.dodge_fit == FtoDodgeFit::ignore) return drawn;
  // Shorter than the shortest FTO the ranges draw is no FTO.
  const double shortest_m = speed_mps_ * config_.t_a_range_s.x();
  const double room_drawn = room_m(drawn.side, context, appear_m, drawn.half_length_m);
  if (room_drawn >= drawn.half_length_m) return drawn;
  Dodge fitted = drawn;
  if (config_.dodge_fit == FtoDodgeFit::other_side) {
    const double room_other = room_m(opposite(drawn.side), context, appear_m, drawn.half_length_m);
    if (room_other >= drawn.half_length_m) return Dodge{opposite(drawn.side), drawn.half_length_m};
    if (room_other > room_drawn) fitted.side = opposite(drawn.side);
    fitted.half_length_m = std::max(room_drawn, room_other);
  } else {
    fitted.half_length_m = room_drawn;
  }
  if (fitted.half_length_m < shortest_m) return std::nullopt;
  return fitted;
}

void FtoInjector::remember(const FilterContext& context, const RangeScan& scan) {
  const Eigen::Vector2d origin = sensor_origin_W(context.pose, scan);
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    const double angle = context.pose.yaw_rad + scan.angle_rad[i];
    const Eigen::Vector2d p = origin + scan.range_m[i] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    // The border has its own rule (and the fence's hits are no obstacle).
    if (room_.workspace && on_border(*room_.workspace, p)) continue;
    sensed_.add(p);
  }
}

bool FtoInjector::held_back(const FilterContext& context) {
  // The avoider is going round something real (no FTO was there at the last tick).
  if (config_.hold_while_avoiding && context.avoiding && !was_active_) {
    ++holds_.avoiding;
    return true;
  }
  if (config_.hold_after_no_progress_s && context.no_progress_s >= *config_.hold_after_no_progress_s) {
    ++holds_.no_progress;
    return true;
  }
  return false;
}

void FtoInjector::place(const ScheduledFto& fto, const FilterContext& context, double max_range_m) {
  const double appear_m = config_.appear_distance_m.value_or(max_range_m);
  const Dodge drawn{dodge_side(fto), speed_mps_ * fto.times.t_a};  // l / 2 = v t_a
  const std::optional<Dodge> dodge = fit_inside(drawn, context, appear_m);
  if (!dodge) {
    ++holds_.no_room;
    return;
  }
  const SegmentFrame frame = segment_frame(config_, context.pose, appear_m, dodge->side);
  FtoRecord record;
  record.index = static_cast<std::int64_t>(records_.size()) + 1;
  record.draw = fto.index;
  record.t_s = fto.times.t_s;
  record.t_a = fto.times.t_a;
  record.tau_s = fto.tau_s;
  record.placed_s = context.t_s;
  record.side = dodge->side;
  record.side_drawn = drawn.side;
  record.a_m = frame.centre_m - dodge->half_length_m * frame.along;
  record.b_m = frame.centre_m + dodge->half_length_m * frame.along;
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
  const Eigen::Vector2d origin = sensor_origin_W(context.pose, scan);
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
    // What the robot senses now is real (this filter comes before any fictive obstacle).
    if (config_.dodge_room == FtoDodgeRoom::border_and_sensed) remember(context, scan);
    const FtoSchedule::Change change = schedule_->update(context.t_s);
    if (change.vanished) active_record_.reset();
    if (change.appeared && !held_back(context)) place(*change.appeared, context, scan.max_range_m);
    was_active_ = active_record_.has_value();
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
