#pragma once
// The perimeter as an intruder who wants to cross it sees a patrol of one robot or many
// (Agmon, Kraus & Kaminka, ICRA 2008; JAIR 42, 2011: penetration detection), computed
// from the robots' recorded centres alone. Exact definitions in docs/metrics.md,
// "Penetration detection and section idleness".
// * The contour (the mission's closed loop of waypoints) is cut into K sections of equal
//   length, K = max(1, round(L / section_m)); a section's place is its middle.
// * A section is watched while some robot's centre lies within `range_m` of its place (a
//   watch: a maximal run of such samples, robots merged where their runs overlap).
// * An intruder at a section who needs T seconds is detected when its [t0, t0 + T]
//   meets a watch.
//   - random start: t0 uniform on [a, b - T], the recorded span [a, b];
//   - full knowledge: t0 = the end of a watch (a robot has just gone out of range), for
//     every watch that ends by b - T; the share of them detected (the random start's
//     figure where no watch ends in that span).
// * Idleness of a section: the time between consecutive passes of it by any robot. A
//   robot passes a section when its centre's nearest point on the loop moves past the
//   section's middle (either way; the time interpolated between the two samples), while
//   the centre lies within `corridor_m` of the loop: a dodge off the contour still passes.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

/// One robot's centre at one time.
struct TimedPoint {
  double t_s = 0.0;
  Eigen::Vector2d p_m{0.0, 0.0};
};
/// A robot's recorded centres, in time order.
using RobotTrack = std::vector<TimedPoint>;

/// A stretch of time a place was watched, and its moment of closest approach.
struct Watch {
  double from_s = 0.0;
  double to_s = 0.0;
  double closest_s = 0.0;
  double closest_m = 0.0;  ///< the least distance of a centre from the place (m)
};

/// The watches of `place_m` by any of `tracks`, in time order.
std::vector<Watch> watches_of(const Eigen::Vector2d& place_m, std::span<const RobotTrack> tracks, double range_m);

/// Penetration detection for an intruder who starts at a uniform time on [a_s, b_s - T];
/// empty when b_s - a_s <= T.
std::optional<double> ppd_random_start(std::span<const Watch> watches, double a_s, double b_s, double intruder_s);

/// Penetration detection for the intruder who starts as each watch ends (within [a_s,
/// b_s - T]); empty when no watch ends there.
std::optional<double> ppd_full_knowledge(std::span<const Watch> watches, double a_s, double b_s, double intruder_s);

/// A section of the contour: where it lies along the loop and its place.
struct Section {
  double s_m = 0.0;  ///< arc length of its middle from the loop's first waypoint (m)
  Eigen::Vector2d place_m{0.0, 0.0};
};

/// The closed loop through `loop_m` cut into sections about `section_m` long.
std::vector<Section> contour_sections(std::span<const Eigen::Vector2d> loop_m, double section_m);

/// For each of the `count` equal sections of the loop, the times robots pass it (in time
/// order): the crossings of its middle by each centre's nearest point on the loop, for
/// centres within `corridor_m` of the loop.
std::vector<std::vector<double>> section_passes(std::span<const Eigen::Vector2d> loop_m, std::size_t count,
                                                std::span<const RobotTrack> tracks, double corridor_m);

/// What the patrol leaves an intruder, over every section.
struct PerimeterWatch {
  struct PerSection {
    Section section;
    std::optional<double> ppd_random;
    std::optional<double> ppd_full_knowledge;
    std::size_t watches = 0;
    std::size_t passes = 0;
    std::optional<double> idleness_mean_s;   ///< over its consecutive passes
    std::optional<double> idleness_worst_s;  ///< the longest
  };
  std::vector<PerSection> sections;
  double intruder_s = 0.0;
  std::optional<double> ppd_random;           ///< the lowest of any section
  std::optional<std::size_t> weakest_random;  ///< the section with it (the first of equals)
  std::optional<double> ppd_full_knowledge;   ///< the lowest of any section
  std::optional<std::size_t> weakest_full;    ///< the section with it (the first of equals)
  std::optional<double> idleness_mean_s;      ///< the mean of the sections' means
  std::optional<double> idleness_worst_s;     ///< the longest of any section
  std::size_t unwatched_sections = 0;         ///< sections passed fewer than twice
};

/// Within this of the loop a centre's nearest point on it times its passes (m).
inline constexpr double kPassCorridorM = 2.0;

/// The figures for `tracks` over the span [a_s, b_s] (a team: one track per robot).
PerimeterWatch perimeter_watch(std::span<const Eigen::Vector2d> loop_m, double section_m,
                               std::span<const RobotTrack> tracks, double range_m, double intruder_s, double a_s,
                               double b_s);

}  // namespace protean::sim::metrics
