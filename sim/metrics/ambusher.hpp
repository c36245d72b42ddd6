#pragma once
// An ambusher who learns where the robot passes from the laps it has watched. The patrol
// contour's sides (waypoint i to i + 1, the last back to the first) carry cross-sections
// every `spacing_m`, from `corner_margin_m` after a side's start to `corner_margin_m`
// before its end. At each section the ambusher aims a spot of radius `hit_radius_m` at
// the lateral offset where most of the laps it learns from crossed; a lap is hit there
// when its crossing lies within the spot.
//
// A lap's crossing of a section: the first time in that lap, while the mission's goal is
// the side's end waypoint, that the robot's position passes the section going forward
// along the side (interpolated between control-rate positions); its offset is the signed
// distance from the side's line, positive to the left. A lap with no such crossing is not
// hit there. Exact definitions in docs/metrics.md.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

struct AmbushSettings {
  std::vector<Eigen::Vector2d> waypoints_m;  ///< the patrol contour, closed
  double spacing_m = 0.5;
  double corner_margin_m = 1.0;
  double hit_radius_m = 0.3;
};

/// A section's place on the contour.
struct AmbushSection {
  std::size_t side = 0;  ///< from waypoint `side` to the next
  double along_m = 0.0;  ///< from the side's start
  Eigen::Vector2d point_m{0.0, 0.0};
};

/// One lap's crossing of one section.
struct AmbushPass {
  std::int64_t lap = 0;  ///< 1-based
  double offset_m = 0.0;
  double t_s = 0.0;
};

/// Where an ambusher aims from some crossings, and how many of them that spot covers.
struct AmbushAim {
  double offset_m = 0.0;
  std::size_t covered = 0;
};
/// The spot of radius `hit_radius_m` covering the most offsets; among equals, the one
/// whose centre is nearest the side's line, its centre midway in the range of centres
/// that cover the same offsets. Empty without offsets.
std::optional<AmbushAim> best_aim(std::vector<double> offsets_m, double hit_radius_m);

class Ambusher {
 public:
  explicit Ambusher(AmbushSettings settings);

  /// The robot's position at the next control tick, the mission's goal waypoint at that
  /// tick and the lap under way (1-based: completed laps + 1).
  void observe(const Eigen::Vector2d& position_m, double t_s, std::size_t goal_index, std::int64_t lap);

  const std::vector<AmbushSection>& sections() const { return sections_; }
  /// Each section's passes, in lap order.
  const std::vector<std::vector<AmbushPass>>& passes() const { return passes_; }
  const AmbushSettings& settings() const { return settings_; }

 private:
  AmbushSettings settings_;
  std::vector<AmbushSection> sections_;
  std::vector<std::size_t> first_section_;  ///< per side, the index of its first section (and one past the last side)
  std::vector<std::vector<AmbushPass>> passes_;
  std::optional<Eigen::Vector2d> previous_m_;
  double previous_t_s_ = 0.0;
};

/// What the ambusher gets out of the laps 1..laps (the completed ones).
struct AmbushReport {
  std::size_t sections = 0;
  /// In-sample: it learns on every lap and is scored on the same laps (an upper bound).
  /// Out-of-sample: it learns on laps 1..laps/2 and is scored on the rest.
  struct Score {
    double weakest_hit = 0.0;  ///< the highest per-lap hit probability of any section
    double median_hit = 0.0;   ///< the median over the sections
    AmbushSection weakest;     ///< the first section with the highest
  };
  std::optional<Score> in_sample, out_of_sample;
  /// Arrival times: per section, the standard deviation over the laps of the crossing
  /// time after its lap's start, and of the time since the previous lap's crossing
  /// there; their medians over the sections, and their values at the in-sample weakest.
  std::optional<double> arrival_sd_median_s, interval_sd_median_s;
  std::optional<double> weakest_arrival_sd_s, weakest_interval_sd_s;
};

/// `lap_start_s[i]` is lap i + 1's start; only laps with a start count.
AmbushReport ambush_report(const Ambusher& ambusher, const std::vector<double>& lap_start_s);

}  // namespace protean::sim::metrics
