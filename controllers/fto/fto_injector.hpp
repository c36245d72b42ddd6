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

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "controllers/fto/fto_config.hpp"
#include "controllers/fto/fto_filter.hpp"
#include "controllers/fto/fto_schedule.hpp"

namespace protean::controllers {

class FtoInjector final : public FtoFilter {
 public:
  /// `speed_mps` is v in l = 2 v t_a; `corridor_half_width_m` decides "in the way".
  FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m, std::uint64_t seed);

  void apply(const FilterContext& context, RangeScan& scan) override;

  std::optional<std::int64_t> active_index() const override;
  const std::vector<FtoRecord>& records() const override { return records_; }
  std::vector<const FtoRecord*> active() const override;
  void mark_active_avoided() override;

 private:
  int dodge_side(const ScheduledFto& fto) const;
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
};

}  // namespace protean::controllers
