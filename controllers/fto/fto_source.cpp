#include "controllers/fto/fto_source.hpp"

#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>

#include "controllers/fto/keyed_source.hpp"

namespace protean::controllers {

namespace {
DodgeSide side_from(double unit) {
  const double digit = 1024.0 * unit - std::floor(1024.0 * unit);
  return digit < 0.5 ? DodgeSide::left : DodgeSide::right;
}
}  // namespace

double scale_unit(double u, const Eigen::Vector2d& range) { return (range.y() - range.x()) * u + range.x(); }

CatMapSource::CatMapSource(const Eigen::Vector2d& seed_xy, const Eigen::Vector2d& t_s_range_s,
                           const Eigen::Vector2d& t_a_range_s)
    : xy_(seed_xy), t_s_range_s_(t_s_range_s), t_a_range_s_(t_a_range_s) {}

Eigen::Vector2d CatMapSource::step(const Eigen::Vector2d& xy) {
  // For the sums of a state in [0, 1)^2 (0 <= s < 3) subtracting the integer part is
  // exact, so it equals fmod(s, 1) bit for bit at a fraction of fmod's cost (the seed
  // check at load time runs a million steps); anything else goes through fmod.
  auto fraction = [](double s) {
    if (s >= 0.0 && s < 3.0) return s - static_cast<double>(static_cast<int>(s));  // truncation: no branch
    return std::fmod(s, 1.0);
  };
  return {fraction(xy.x() + xy.y()), fraction(xy.x() + 2.0 * xy.y())};
}

FtoTimes CatMapSource::next() {
  xy_ = step(xy_);
  return {scale_unit(xy_.x(), t_s_range_s_), scale_unit(xy_.y(), t_a_range_s_), side_from(xy_.x())};
}

std::uint64_t CatMapLatticeSource::to_lattice(double unit) {
  // Exact: scaling by a power of two keeps the mantissa, and unit < 1 keeps it below 2^64.
  return static_cast<std::uint64_t>(std::ldexp(unit, 64));
}

double CatMapLatticeSource::to_unit(std::uint64_t value) { return std::ldexp(static_cast<double>(value >> 11), -53); }

CatMapLatticeSource::CatMapLatticeSource(const Eigen::Vector2d& seed_xy, const Eigen::Vector2d& t_s_range_s,
                                         const Eigen::Vector2d& t_a_range_s)
    : x_(to_lattice(seed_xy.x())), y_(to_lattice(seed_xy.y())), t_s_range_s_(t_s_range_s), t_a_range_s_(t_a_range_s) {}

FtoTimes CatMapLatticeSource::next() {
  const std::uint64_t x = x_ + y_;
  const std::uint64_t y = x_ + 2 * y_;
  x_ = x;
  y_ = y;
  const double u = to_unit(x_);
  return {scale_unit(u, t_s_range_s_), scale_unit(to_unit(y_), t_a_range_s_), side_from(u)};
}

Mt19937Source::Mt19937Source(std::uint64_t seed, const Eigen::Vector2d& t_s_range_s, const Eigen::Vector2d& t_a_range_s)
    : rng_(seed), t_s_range_s_(t_s_range_s), t_a_range_s_(t_a_range_s) {}

FtoTimes Mt19937Source::next() {
  // Bits to [0, 1) by hand: std::uniform_real_distribution differs between libraries.
  auto unit = [this]() { return std::ldexp(static_cast<double>(rng_() >> 11), -53); };
  const double u = unit();
  const double v = unit();
  const DodgeSide side = (rng_() >> 63) != 0 ? DodgeSide::left : DodgeSide::right;
  return {scale_unit(u, t_s_range_s_), scale_unit(v, t_a_range_s_), side};
}

std::unique_ptr<FtoSource> make_fto_source(const FtoConfig& config, std::uint64_t seed) {
  switch (config.source) {
    case FtoSourceKind::cat_map:
      return std::make_unique<CatMapSource>(config.seed_xy, config.t_s_range_s, config.t_a_range_s);
    case FtoSourceKind::cat_map_lattice:
      return std::make_unique<CatMapLatticeSource>(config.seed_xy, config.t_s_range_s, config.t_a_range_s);
    case FtoSourceKind::mt19937:
      return std::make_unique<Mt19937Source>(seed, config.t_s_range_s, config.t_a_range_s);
    case FtoSourceKind::keyed: {
      const auto key = parse_fto_key(config.key_hex);
      if (!key) throw std::invalid_argument("fto.key_hex must be 64 hex digits or empty");
      return std::make_unique<KeyedSource>(*key, seed, config.t_s_range_s, config.t_a_range_s);
    }
    case FtoSourceKind::scripted:
      return nullptr;
  }
  return nullptr;
}

namespace {
std::optional<std::uint64_t> find_cat_map_cycle(const Eigen::Vector2d& seed_xy, bool lattice, std::uint64_t max_steps);
}  // namespace

std::optional<std::uint64_t> cat_map_cycle_length(const Eigen::Vector2d& seed_xy, bool lattice,
                                                  std::uint64_t max_steps) {
  // A million steps of the map take about 10 ms, and every scenario read checks its seed:
  // a process answers each question once (runs of a study share their seeds).
  struct Answer {
    Eigen::Vector2d seed_xy;
    bool lattice;
    std::uint64_t max_steps;
    std::optional<std::uint64_t> length;
  };
  constexpr std::size_t kKept = 64;
  static std::mutex mutex;
  static std::deque<Answer> kept;
  {
    const std::lock_guard lock(mutex);
    for (const Answer& a : kept) {
      if (a.seed_xy == seed_xy && a.lattice == lattice && a.max_steps == max_steps) return a.length;
    }
  }
  const auto length = find_cat_map_cycle(seed_xy, lattice, max_steps);
  const std::lock_guard lock(mutex);
  kept.push_back({seed_xy, lattice, max_steps, length});
  if (kept.size() > kKept) kept.pop_front();
  return length;
}

namespace {

std::optional<std::uint64_t> find_cat_map_cycle(const Eigen::Vector2d& seed_xy, bool lattice, std::uint64_t max_steps) {
  // Brent's cycle detection on the map's own state: O(1) memory.
  auto run = [&](auto state, auto step) -> std::optional<std::uint64_t> {
    auto tortoise = state;
    auto hare = step(state);
    std::uint64_t power = 1;
    std::uint64_t length = 1;
    for (std::uint64_t steps = 1; steps <= max_steps; ++steps) {
      if (hare == tortoise) return length;
      if (power == length) {
        tortoise = hare;
        power *= 2;
        length = 0;
      }
      hare = step(hare);
      ++length;
    }
    return std::nullopt;
  };
  if (lattice) {
    CatMapLatticeSource source(seed_xy, {0, 1}, {0, 1});
    using State = std::pair<std::uint64_t, std::uint64_t>;
    return run(State{source.x(), source.y()}, [](const State& s) {
      return State{s.first + s.second, s.first + 2 * s.second};
    });
  }
  using State = std::pair<double, double>;
  return run(State{seed_xy.x(), seed_xy.y()}, [](const State& s) {
    const Eigen::Vector2d next = CatMapSource::step({s.first, s.second});
    return State{next.x(), next.y()};
  });
}

}  // namespace

}  // namespace protean::controllers
