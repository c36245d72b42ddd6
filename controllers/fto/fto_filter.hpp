#pragma once
// A sensor filter that injects fictive-temporary obstacles (the paper's method). The run
// asks it what it injected, for ftos.csv, the metrics and the pictures; the avoider never
// learns of it (it sees rays). `fto_injector` is the built-in one; a plugin may replace
// it by implementing this interface and naming itself in `controller.filters`.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "controllers/core/sensor_filter.hpp"
#include "controllers/fto/fto_source.hpp"

namespace protean::controllers {

struct FtoRecord {
  std::int64_t index = 0;               ///< 1-based, among the FTOs that appeared
  std::int64_t draw = 0;                ///< j of eq. 2: the source's draw it came from (FTOs held back have draws too)
  double t_s = 0.0;                     ///< wait since the previous FTO ended (s)
  double t_a = 0.0;                     ///< active time (s)
  double tau_s = 0.0;                   ///< absolute appearance time, eq. 2 (s)
  double placed_s = 0.0;                ///< control tick at which it was placed (s)
  std::optional<DodgeSide> side;        ///< the side dodged; none for a scripted FTO
  std::optional<DodgeSide> side_drawn;  ///< the side the tie rule drew (differs from `side` when the border turned it)
  Eigen::Vector2d a_m{0, 0};            ///< segment end (scripted: bounding-box min corner)
  Eigen::Vector2d b_m{0, 0};            ///< other end (scripted: bounding-box max corner)
  std::vector<Eigen::Vector2d> polygon_m;  ///< the obstacle itself, world frame
  bool in_way = false;                     ///< it blocked the straight way to the goal at some tick
  bool avoided = false;                    ///< the avoider left motion-to-goal while it was active (set by the run)
};

/// FTOs whose time came but that did not appear, by why (the mission came first).
struct FtoHolds {
  std::int64_t no_room = 0;      ///< no dodge fitted in the free room (inside the border, clear of sensed obstacles)
  std::int64_t avoiding = 0;     ///< the avoider was going round a real obstacle
  std::int64_t no_progress = 0;  ///< the mission had stalled
  std::int64_t total() const { return no_room + avoiding + no_progress; }
};

class FtoFilter : public SensorFilter {
 public:
  /// Index of the active FTO (the latest one for scripted overlaps), if any.
  virtual std::optional<std::int64_t> active_index() const = 0;
  /// Every FTO that has appeared so far, in order.
  virtual const std::vector<FtoRecord>& records() const = 0;
  /// The FTOs active now (for drawing).
  virtual std::vector<const FtoRecord*> active() const = 0;
  /// Marks the active FTOs as avoided (the run calls it when the avoider is avoiding).
  virtual void mark_active_avoided() = 0;
  /// The FTOs held back so far.
  virtual FtoHolds holds() const { return {}; }
};

/// The stand-in when the filter chain holds no FTO filter: no FTOs.
class NoFtos final : public FtoFilter {
 public:
  void apply(const FilterContext&, RangeScan&) override {}
  std::optional<std::int64_t> active_index() const override { return std::nullopt; }
  const std::vector<FtoRecord>& records() const override { return records_; }
  std::vector<const FtoRecord*> active() const override { return {}; }
  void mark_active_avoided() override {}

 private:
  std::vector<FtoRecord> records_;
};

}  // namespace protean::controllers
