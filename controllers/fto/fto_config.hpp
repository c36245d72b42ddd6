#pragma once
// Fictive-temporary obstacles (FTOs): when they appear (the chaotic source) and how
// they are shaped and placed in front of the robot (the injector).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace protean::controllers {

enum class FtoSourceKind { cat_map, cat_map_lattice, mt19937, scripted };
enum class FtoPlacement { offset, centred };

/// An FTO with a fixed shape and schedule (the paper's figures 1-3).
struct ScriptedFtoConfig {
  std::vector<Eigen::Vector2d> polygon_m;  ///< closed outline in the world frame (m)
  double start_s = 0.0;                    ///< absolute activation time (s)
  double active_s = 1.0;                   ///< how long it stays active (s)
};

struct FtoConfig {
  bool enabled = true;
  FtoSourceKind source = FtoSourceKind::cat_map;
  Eigen::Vector2d seed_xy{0.18, 0.35};       ///< cat-map initial state in (0,1)^2 (paper's seeds)
  Eigen::Vector2d t_s_range_s{2.0, 20.0};    ///< [t_s,min, t_s,max] (s), paper case 1
  Eigen::Vector2d t_a_range_s{0.3, 2.5};     ///< [t_a,min, t_a,max] (s), paper case 1
  double appear_distance_m = 0.35;           ///< segment centre ahead of the robot (m), < sensor range
  double thickness_m = 0.01;                 ///< the "very thin rectangle" (m)
  FtoPlacement placement = FtoPlacement::offset;  ///< offset: side from the source; centred: paper
  double side_offset_m = 0.05;               ///< lateral shift that makes the dodge side (m)
  std::optional<double> length_speed_mps;    ///< v in l = 2 v t_a; empty: the cruise speed
  std::vector<ScriptedFtoConfig> scripted;   ///< used when source is scripted
};

}  // namespace protean::controllers
