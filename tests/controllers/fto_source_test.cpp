#include "controllers/fto/fto_source.hpp"

#include <catch2/catch.hpp>

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

namespace {
const Eigen::Vector2d kSeed{0.18, 0.35};
const Eigen::Vector2d kCase1Ts{2.0, 20.0};
const Eigen::Vector2d kCase1Ta{0.3, 2.5};
}  // namespace

TEST_CASE("the cat map gives the paper's first FTO and the exact next ones", "[controllers][fto]") {
  CatMapSource source(kSeed, kCase1Ts, kCase1Ta);
  // (x, y): (0.53, 0.88), (0.41, 0.29), (0.70, 0.99), (0.69, 0.68) up to rounding.
  const double expected[][2] = {{11.54, 2.236}, {9.38, 0.938}, {14.6, 2.478}, {14.42, 1.796}};
  for (const auto& e : expected) {
    const FtoTimes times = source.next();
    CHECK_THAT(times.t_s, WithinAbs(e[0], 1e-9));
    CHECK_THAT(times.t_a, WithinAbs(e[1], 1e-9));
  }
}

TEST_CASE("the lattice cat map is exact: the inverse map retraces every step", "[controllers][fto]") {
  CatMapLatticeSource source(kSeed, kCase1Ts, kCase1Ta);
  const std::uint64_t x0 = source.x();
  const std::uint64_t y0 = source.y();
  CHECK(x0 == CatMapLatticeSource::to_lattice(0.18));
  for (int i = 0; i < 100000; ++i) source.next();
  std::uint64_t x = source.x();
  std::uint64_t y = source.y();
  for (int i = 0; i < 100000; ++i) {  // A^-1 = [[2, -1], [-1, 1]] mod 2^64
    const std::uint64_t px = 2 * x - y;
    const std::uint64_t py = y - x;
    x = px;
    y = py;
  }
  CHECK(x == x0);
  CHECK(y == y0);
  // Its first value matches the double map's to double precision.
  CatMapLatticeSource lattice(kSeed, kCase1Ts, kCase1Ta);
  CHECK_THAT(lattice.next().t_s, WithinAbs(11.54, 1e-9));
}

TEST_CASE("seeds on short periodic orbits are found, the paper's seed is not on one", "[controllers][fto]") {
  CHECK(cat_map_cycle_length({0.5, 0.5}, false) == 3u);
  CHECK(cat_map_cycle_length({0.5, 0.5}, true) == 3u);
  CHECK(cat_map_cycle_length({0.25, 0.5}, false).has_value());
  CHECK_FALSE(cat_map_cycle_length(kSeed, false).has_value());
  CHECK_FALSE(cat_map_cycle_length(kSeed, true).has_value());
}

TEST_CASE("every source stays in its ranges and is reproducible", "[controllers][fto]") {
  FtoConfig config;
  for (const auto kind :
       {FtoSourceKind::cat_map, FtoSourceKind::cat_map_lattice, FtoSourceKind::mt19937, FtoSourceKind::keyed}) {
    config.source = kind;
    auto a = make_fto_source(config, 7);
    auto b = make_fto_source(config, 7);
    int left = 0;
    for (int i = 0; i < 10000; ++i) {
      const FtoTimes t = a->next();
      const FtoTimes u = b->next();
      REQUIRE(t.t_s == u.t_s);
      REQUIRE(t.t_a == u.t_a);
      REQUIRE(t.t_s >= 2.0);
      REQUIRE(t.t_s < 20.0);
      REQUIRE(t.t_a >= 0.3);
      REQUIRE(t.t_a < 2.5);
      left += t.side == DodgeSide::left;
    }
    CHECK(left > 4000);  // both sides, roughly evenly
    CHECK(left < 6000);
  }
}
