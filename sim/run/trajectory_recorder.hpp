#pragma once
// trajectory.csv: one row per recording tick with the robot's pose, velocities, each
// wheel's speed, torque and slip, and what the controller asked for.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "controllers/core/types.hpp"
#include "sim/robot/robot_state.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/trajectory_table.hpp"

namespace protean::sim {

struct TrajectorySample {
  double t_s = 0.0;
  controllers::Pose2 pose;
  BodyVelocity velocity;
  std::optional<WheelState> left;  ///< none for an engine without wheels: empty cells
  std::optional<WheelState> right;
  controllers::DriveCommand command;  ///< the limited command in force
  std::size_t goal_index = 0;
  std::string_view mode;
  std::int64_t fto_index = 0;     ///< the active FTO (1-based), 0 when none
  controllers::Pose2 kinematic;   ///< where the commands alone would have taken the robot
  double tracking_error_m = 0.0;  ///< its distance to the real pose
};

class TrajectoryRecorder {
 public:
  /// Writes `file`; also fills `table` (when given) with the same columns.
  explicit TrajectoryRecorder(const std::filesystem::path& file, TrajectoryTable* table = nullptr);
  void record(const TrajectorySample& sample);
  /// Renames the file into place; rows written so far stay valid whatever ended the run.
  void finish();
  std::int64_t rows() const { return rows_; }
  /// False once a write failed (disk full, file size limit, folder gone).
  bool ok() { return static_cast<bool>(file_.stream()); }

  static const char* header();

 private:
  void number(double value);
  void integer(std::int64_t value);
  void empty();
  void text(std::string_view value);

  AtomicOutputFile file_;
  TrajectoryTable* table_;
  std::size_t column_ = 0;
  std::string line_;
  std::int64_t rows_ = 0;
  /// Each number column's last value and its text with the comma (length 0: none kept).
  struct Written {
    std::uint64_t bits = 0;
    std::array<char, 40> text{};
    std::uint8_t length = 0;
  };
  std::vector<Written> last_;
};

}  // namespace protean::sim
