#pragma once
// Where FTO timings come from: one (t_s, t_a, side) per FTO, from a chaotic map or a
// baseline generator, scaled into the configured ranges (the paper's eq. 5).

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "controllers/fto/fto_config.hpp"

namespace protean::controllers {

enum class DodgeSide : int { right = -1, left = 1 };

/// The other side.
constexpr DodgeSide opposite(DodgeSide side) { return side == DodgeSide::left ? DodgeSide::right : DodgeSide::left; }
/// +1 for left, -1 for right: the sign of a dodge's offset along the robot's left.
constexpr double sign_of(DodgeSide side) { return static_cast<double>(static_cast<int>(side)); }
/// +1 left, -1 right, 0 for none (a scripted FTO has no side): how files write a side.
constexpr int side_number(const std::optional<DodgeSide>& side) { return side ? static_cast<int>(*side) : 0; }

struct FtoTimes {
  double t_s = 0.0;  ///< wait from the previous FTO's end to this one's start (s)
  double t_a = 0.0;  ///< how long this one stays active (s)
  DodgeSide side = DodgeSide::left;
};

class FtoSource {
 public:
  virtual ~FtoSource() = default;
  virtual FtoTimes next() = 0;
};

/// Affine scaling of eq. 5: a unit value u in [0, 1) to min + (max - min) u.
double scale_unit(double u, const Eigen::Vector2d& range);

/// Arnold's cat map on [0, 1)^2 in IEEE doubles, exactly as eq. 4:
/// x' = (x + y) mod 1, y' = (x + 2y) mod 1; t_s from x, t_a from y (eq. 5); the dodge
/// side from a further digit of x (left when frac(1024 x) < 0.5).
class CatMapSource final : public FtoSource {
 public:
  CatMapSource(const Eigen::Vector2d& seed_xy, const Eigen::Vector2d& t_s_range_s, const Eigen::Vector2d& t_a_range_s);
  FtoTimes next() override;
  /// The map's state after the last next().
  const Eigen::Vector2d& state() const { return xy_; }
  static Eigen::Vector2d step(const Eigen::Vector2d& xy);

 private:
  Eigen::Vector2d xy_;
  Eigen::Vector2d t_s_range_s_;
  Eigen::Vector2d t_a_range_s_;
};

/// The same map on the integer lattice (Z / 2^64)^2, where it is exact and identical on
/// every platform: X' = X + Y, Y' = X + 2Y (mod 2^64). The seed maps to the lattice by
/// X0 = x0 * 2^64 (exact: a double in (0, 1) times 2^64 is an integer below 2^64);
/// outputs use x = X / 2^64.
class CatMapLatticeSource final : public FtoSource {
 public:
  CatMapLatticeSource(const Eigen::Vector2d& seed_xy, const Eigen::Vector2d& t_s_range_s,
                      const Eigen::Vector2d& t_a_range_s);
  FtoTimes next() override;
  std::uint64_t x() const { return x_; }
  std::uint64_t y() const { return y_; }
  static std::uint64_t to_lattice(double unit);
  static double to_unit(std::uint64_t value);

 private:
  std::uint64_t x_;
  std::uint64_t y_;
  Eigen::Vector2d t_s_range_s_;
  Eigen::Vector2d t_a_range_s_;
};

/// A non-chaotic baseline: a seeded std::mt19937_64, uniform in the ranges, fair side.
class Mt19937Source final : public FtoSource {
 public:
  Mt19937Source(std::uint64_t seed, const Eigen::Vector2d& t_s_range_s, const Eigen::Vector2d& t_a_range_s);
  FtoTimes next() override;

 private:
  std::mt19937_64 rng_;
  Eigen::Vector2d t_s_range_s_;
  Eigen::Vector2d t_a_range_s_;
};

/// Creates the configured source (not for the scripted kind). `seed` feeds mt19937.
std::unique_ptr<FtoSource> make_fto_source(const FtoConfig& config, std::uint64_t seed);

/// If the cat-map orbit of `seed_xy` (in the source's own arithmetic) returns to a state
/// it had within `max_steps`, its period (a short periodic orbit: such seeds are refused).
std::optional<std::uint64_t> cat_map_cycle_length(const Eigen::Vector2d& seed_xy, bool lattice,
                                                  std::uint64_t max_steps = 1u << 20);

}  // namespace protean::controllers
