#pragma once
// Has the robot come round to where it has already been? Watches the path as
// breadcrumbs (a point and the direction of travel every few centimetres of path): a loop
// is closed when the robot comes back within a small radius of an earlier breadcrumb,
// going the same way, having gone well away from it and a real distance since, round
// some area (not to and fro). Boundary following that
// goes all the way round an obstacle closes a loop where it started; an avoider that
// repeats itself anywhere else closes one too.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace protean::controllers {

struct LoopDetectorConfig {
  double return_radius_m = 0.2;         ///< back on an earlier breadcrumb within this (m)
  double leave_radius_m = 0.6;          ///< having first got this far from it (m)
  double min_path_m = 1.5;              ///< and driven at least this far since it (m)
  double max_heading_change_rad = 1.0;  ///< heading within this of the breadcrumb's
  /// and the path since it goes round this much area (shoelace, m^2): going to and fro
  /// over the same ground encloses none, going round the smallest obstacle at a 0.3 m
  /// clearance encloses 0.28 m^2.
  double min_area_m2 = 0.2;
  double spacing_m = 0.1;               ///< path between breadcrumbs (m)
  std::size_t max_breadcrumbs = 20000;  ///< older ones are dropped (2 km of path)
};

/// A closed loop: when the robot was first at the point it came back to, when it came
/// back, and the path in between.
struct ClosedLoop {
  double since_s = 0.0;
  double at_s = 0.0;
  double path_m = 0.0;
};

class LoopDetector {
 public:
  explicit LoopDetector(LoopDetectorConfig config = {}) : config_(config) {}

  /// Starts watching afresh from here (earlier breadcrumbs are forgotten).
  void start(const Eigen::Vector2d& position_m, double yaw_rad, double t_s);
  void stop();
  bool running() const { return running_; }
  /// Path driven since the watch started (m).
  double path_m() const { return path_m_; }

  /// Advances along the path; returns the loop this position closes, if any (and then
  /// watches afresh from here).
  std::optional<ClosedLoop> update(const Eigen::Vector2d& position_m, double yaw_rad, double t_s);

 private:
  /// The signed area the path encloses from breadcrumb `first` to `position_m` (m^2).
  double area_since(std::size_t first, const Eigen::Vector2d& position_m) const;

  struct Breadcrumb {
    Eigen::Vector2d position_m;
    double yaw_rad;  ///< direction of travel there
    double t_s;
    double path_m;      ///< path length when it was laid
    double farthest_m;  ///< farthest the robot has been from it since
  };
  LoopDetectorConfig config_;
  bool running_ = false;
  std::vector<Breadcrumb> breadcrumbs_;
  Eigen::Vector2d last_m_{0, 0};
  double path_m_ = 0.0;
  double next_breadcrumb_m_ = 0.0;
  double travel_rad_ = 0.0;  ///< direction of travel: the heading, or its opposite when backing
};

}  // namespace protean::controllers
