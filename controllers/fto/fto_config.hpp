#pragma once
// Fictive-temporary obstacles (FTOs): when they appear (the chaotic source) and how
// they are shaped and placed in front of the robot (the injector).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers {

enum class FtoSourceKind { cat_map, cat_map_lattice, mt19937, keyed, scripted };
/// centred: the paper's (the segment's centre on the robot's heading); offset: the same
/// with the tie rule `source` (kept so that files that name it run as they did).
enum class FtoPlacement { offset, centred };
/// Which of a centred segment's two tied ends the avoider is led to: the side the source
/// draws with the times, always left or right, or alternately.
enum class FtoTieRule { source, left, right, alternate };
/// Where the segment stays while active: fixed in the world where it appeared, or carried
/// along with the robot (its position, not its turning: "in the robot's mind").
enum class FtoFrame { world, robot };
/// When the drawn dodge does not fit in the room it must keep to (FtoDodgeRoom): dodge to
/// the other side if that one fits whole, else shorten it on the side with more room; or
/// keep the drawn side and shorten it; or ignore the room. An FTO that fits nowhere even
/// at the shortest length the ranges draw does not appear.
enum class FtoDodgeFit { other_side, shorten, ignore };
/// What a dodge keeps its clearance (and a margin) from: the border of W and the real
/// obstacles the robot has sensed so far, or the border only.
enum class FtoDodgeRoom { border_and_sensed, border };

/// An FTO with a fixed shape and schedule (the paper's figures 1-3).
struct ScriptedFtoConfig {
  std::vector<Eigen::Vector2d> polygon_m;  ///< closed outline in the world frame (m)
  double start_s = 0.0;                    ///< absolute activation time (s)
  double active_s = 1.0;                   ///< how long it stays active (s)
};

struct FtoConfig {
  bool enabled = true;
  FtoSourceKind source = FtoSourceKind::cat_map;
  Eigen::Vector2d seed_xy{0.18, 0.35};      ///< cat-map initial state in (0,1)^2 (paper's seeds)
  std::string key_hex;                      ///< keyed source: 64 hex digits; empty: the public zero key
  Eigen::Vector2d t_s_range_s{2.0, 20.0};   ///< [t_s,min, t_s,max] (s), paper case 1
  Eigen::Vector2d t_a_range_s{0.3, 2.5};    ///< [t_a,min, t_a,max] (s), paper case 1
  std::optional<double> appear_distance_m;  ///< segment centre ahead of the robot (m); empty: the sensor's range
  double thickness_m = 0.01;                ///< the "very thin rectangle" (m)
  FtoPlacement placement = FtoPlacement::centred;
  FtoTieRule tie_rule = FtoTieRule::source;
  double side_offset_m = 0.05;  ///< lateral nudge that breaks the tie between the ends (m)
  double tie_tilt_deg = 10.0;   ///< turn of the segment that puts the chosen end farther ahead (deg)
  FtoFrame frame = FtoFrame::world;
  std::optional<double> length_speed_mps;  ///< v in l = 2 v t_a; empty: the cruise speed
  FtoDodgeFit dodge_fit = FtoDodgeFit::other_side;
  FtoDodgeRoom dodge_room = FtoDodgeRoom::border_and_sensed;
  double dodge_margin_m = 0.1;  ///< a dodge keeps the avoider's clearance plus this (m)
  /// No FTO appears while the avoider is going round a real obstacle (it said it was
  /// avoiding at the last tick, Avoider::avoiding(), and no FTO was active then).
  bool hold_while_avoiding = true;
  /// Nor once the mission has made no progress toward its goal for this long (s); empty: never.
  std::optional<double> hold_after_no_progress_s = 10.0;
  std::vector<ScriptedFtoConfig> scripted;  ///< used when source is scripted
};

}  // namespace protean::controllers
