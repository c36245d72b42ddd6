#pragma once
// The paper's interface block as a sensor filter: while an FTO is active it exists in
// the world frame as a thin segment (DESIGN.md) and every ray reads
// min(real range, fictive range). The avoider is never told about FTOs: it sees rays.
//
// Placement: when F_j appears with the robot at x heading h (unit), the segment is
// perpendicular to h, centred at x + appear_distance_m h + shift, of length 2 v t_a.
// The dodge side comes from the source and is realised only through the geometry: in
// `offset` placement the segment is shifted by side_offset_m away from the side the
// robot should take, so that side's end is the nearer one; `centred` is the paper's
// (no shift: the avoider breaks the tie). Scripted FTOs are fixed polygons.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "controllers/core/sensor_filter.hpp"
#include "controllers/fto/fto_config.hpp"
#include "controllers/fto/fto_schedule.hpp"

namespace protean::controllers {

struct FtoRecord {
  std::int64_t index = 0;   ///< 1-based
  double t_s = 0.0;         ///< wait since the previous FTO ended (s)
  double t_a = 0.0;         ///< active time (s)
  double tau_s = 0.0;       ///< absolute appearance time, eq. 2 (s)
  double placed_s = 0.0;    ///< control tick at which it was placed (s)
  int side = 0;             ///< +1 dodge left, -1 dodge right, 0 scripted
  Eigen::Vector2d a_m{0, 0};  ///< segment end (scripted: bounding-box min corner)
  Eigen::Vector2d b_m{0, 0};  ///< other end (scripted: bounding-box max corner)
  std::vector<Eigen::Vector2d> polygon_m;  ///< the obstacle itself, world frame
  bool in_way = false;      ///< it blocked the straight way to the goal at some tick
  bool avoided = false;     ///< the avoider left motion-to-goal while it was active (set by the run)
};

class FtoInjector final : public SensorFilter {
 public:
  /// `speed_mps` is v in l = 2 v t_a; `corridor_half_width_m` decides "in the way".
  FtoInjector(const FtoConfig& config, double speed_mps, double corridor_half_width_m, std::uint64_t seed);

  void apply(const FilterContext& context, RangeScan& scan) override;

  /// Index of the active FTO (the latest one for scripted overlaps), if any.
  std::optional<std::int64_t> active_index() const;
  /// Every FTO that has appeared so far, in order.
  const std::vector<FtoRecord>& records() const { return records_; }
  /// Polygons of the FTOs active now (for drawing).
  std::vector<const FtoRecord*> active() const;
  /// Marks the active FTOs as avoided (the run calls it when the avoider is avoiding).
  void mark_active_avoided();

 private:
  void place(const ScheduledFto& fto, const FilterContext& context);
  void inject(FtoRecord& record, const FilterContext& context, RangeScan& scan);

  FtoConfig config_;
  double speed_mps_;
  double corridor_half_width_m_;
  std::optional<FtoSchedule> schedule_;  ///< empty for scripted FTOs
  std::vector<FtoRecord> records_;
  std::optional<std::size_t> active_record_;
  std::vector<std::size_t> scripted_active_;
};

}  // namespace protean::controllers
