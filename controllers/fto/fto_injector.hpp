#pragma once
// The paper's interface block as a sensor filter: while an FTO is active it exists in
// the world frame as a thin segment (DESIGN.md) and every ray reads
// min(real range, fictive range). The avoider is never told about FTOs: it sees rays.
//
// Placement: when F_j appears with the robot at x heading h (unit), the segment is
// perpendicular to h, centred at x + appear_distance_m h (default: the sensor's range,
// where obstacles enter the field of view), of length 2 v t_a. Its two ends tie; the
// tie rule picks the side the robot is led to (from the source, fixed, or alternating),
// realised only through the geometry: the segment is nudged by side_offset_m away from
// that side, so that end is the nearer one, and turned by tie_tilt_deg so that end is
// farther ahead (what decides when the ends are beyond the sensor's range). In the robot
// frame the segment moves with the robot's position while active. Scripted FTOs are
// fixed polygons.
//
// The mission comes first. A dodge goes round the chosen end to the aim point the
// avoider passes it by (`clearance_m` beyond the end, along the segment). Where that point
// would lie nearer the border of W than the clearance plus `dodge_margin_m`, or the path
// to it and on past it would pass that near a real obstacle the robot has sensed (it
// remembers them), `dodge_fit` turns the dodge to the other side or shortens the
// segment, and an FTO that fits nowhere does not appear. Nor does one whose time comes
// while the avoider is going round a real obstacle, or after the mission has stalled
// (`hold_*`): its time passes unused and the schedule (eq. 2) goes on unchanged.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "controllers/fto/fto_config.hpp"
#include "controllers/fto/fto_filter.hpp"
#include "controllers/fto/fto_schedule.hpp"
#include "controllers/fto/fto_source.hpp"
#include "controllers/fto/sensed_obstacles.hpp"
#include "controllers/mission/workspace.hpp"

namespace protean::controllers {

/// Where a dodge may take the robot: inside the border, passing an end at the clearance.
struct DodgeRoom {
  std::optional<Workspace> workspace;  ///< the border the dodges keep inside; empty: none
  double clearance_m = 0.30;           ///< how far beside an obstacle's end the avoider passes it (m)
};

class FtoInjector final : public FtoFilter {
 public:
  /// `speed_mps` is v in l = 2 v t_a; `corridor_half_width_m` decides "in the way".
  FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m, std::uint64_t seed,
              const DodgeRoom& room = {});
  /// The same injector with FTO times from `source` in place of config.source's (a
  /// plugin's own source, docs/controllers.md, Plugins); config.source must not be scripted.
  FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m,
              std::unique_ptr<FtoSource> source, const DodgeRoom& room = {});

  void apply(const FilterContext& context, RangeScan& scan) override;

  std::optional<std::int64_t> active_index() const override;
  const std::vector<FtoRecord>& records() const override { return records_; }
  std::vector<const FtoRecord*> active() const override;
  void mark_active_avoided() override;
  FtoHolds holds() const override { return holds_; }

 private:
  /// A segment's chosen side and half-length.
  struct Dodge {
    DodgeSide side = DodgeSide::left;
    double half_length_m = 0.0;
  };
  DodgeSide dodge_side(const ScheduledFto& fto) const;
  /// The dodge the border rule allows for the drawn one; empty when none fits.
  std::optional<Dodge> fit_inside(const Dodge& drawn, const FilterContext& context, double appear_m) const;
  /// How long the half-length on `side` may be (at most `wanted_m`) with the dodge in the
  /// free room; negative when not even a point-long one fits.
  double room_m(DodgeSide side, const FilterContext& context, double appear_m, double wanted_m) const;
  /// Remembers the real hits of `scan`.
  void remember(const FilterContext& context, const RangeScan& scan);
  /// Whether the mission holds this FTO back, counting it if so.
  bool held_back(const FilterContext& context);
  void place(const ScheduledFto& fto, const FilterContext& context, double max_range_m);
  void carry_along(FtoRecord& record, const FilterContext& context);
  void inject(FtoRecord& record, const FilterContext& context, RangeScan& scan);

  FtoConfig config_;
  double speed_mps_;
  double corridor_half_width_m_;
  std::optional<FtoSchedule> schedule_;  ///< empty for scripted FTOs
  std::vector<FtoRecord> records_;
  std::optional<std::size_t> active_record_;
  std::vector<std::size_t> scripted_active_;
  Eigen::Vector2d placed_from_m_{0, 0};  ///< where the robot was when the active FTO appeared
  DodgeRoom room_;
  SensedObstacles sensed_;
  FtoHolds holds_;
  bool was_active_ = false;  ///< an FTO was active at the last tick
};

}  // namespace protean::controllers
