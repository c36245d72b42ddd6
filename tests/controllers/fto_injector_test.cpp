#include "controllers/fto/fto_injector.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

namespace {

RangeScan empty_scan(int rays = 72) {
  RangeScan scan;
  scan.max_range_m = 0.5;
  scan.min_range_m = 0.02;
  for (int i = 0; i < rays; ++i) {
    scan.angle_rad.push_back(-std::numbers::pi + 2 * std::numbers::pi * i / rays);
    scan.range_m.push_back(0.5);
  }
  return scan;
}

std::size_t ahead(const RangeScan& scan) { return scan.angle_rad.size() / 2; }  // angle 0

}  // namespace

TEST_CASE("an inactive FTO changes nothing", "[controllers][fto]") {
  FtoConfig config;  // first FTO at t = 11.54 s
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  const RangeScan before = scan;
  injector.apply({5.0, {1, 1, 0}, {11, 1}}, scan);
  CHECK(scan.range_m == before.range_m);
  CHECK_FALSE(injector.active_index());
}

TEST_CASE("an active FTO is a thin perpendicular segment of length 2 v t_a ahead", "[controllers][fto]") {
  FtoConfig config;
  config.placement = FtoPlacement::centred;
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
  REQUIRE(injector.active_index() == 1);
  const FtoRecord& fto = injector.records().at(0);
  CHECK_THAT((fto.b_m - fto.a_m).norm(), WithinAbs(2 * 0.25 * 2.236, 1e-9));
  CHECK_THAT(fto.a_m.x(), WithinAbs(1.35, 1e-12));  // perpendicular to the heading (+x)
  CHECK_THAT(fto.b_m.x(), WithinAbs(1.35, 1e-12));
  CHECK_THAT(0.5 * (fto.a_m.y() + fto.b_m.y()), WithinAbs(1.0, 1e-12));  // centred
  CHECK_THAT(scan.range_m[ahead(scan)], WithinAbs(0.35 - 0.5 * config.thickness_m, 1e-9));
  CHECK(scan.range_m[0] == 0.5);  // behind: untouched
  CHECK(fto.in_way);               // it blocks the straight way to the goal
  CHECK_FALSE(fto.avoided);        // only the run knows whether the avoider reacted
  // Each ray reads min(real, fictive): a real obstacle nearer than the FTO stays.
  RangeScan compound = empty_scan();
  compound.range_m[ahead(compound)] = 0.2;
  compound.range_m[ahead(compound) + 1] = 0.45;
  injector.apply({11.60, {1, 1, 0}, {11, 1}}, compound);
  CHECK(compound.range_m[ahead(compound)] == 0.2);
  CHECK(compound.range_m[ahead(compound) + 1] < 0.45);
}

TEST_CASE("offset placement shifts the segment away from the dodge side", "[controllers][fto]") {
  FtoConfig config;  // the first cat-map FTO dodges right
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({11.55, {1, 1, 0}, {11, 1}}, scan);
  const FtoRecord& fto = injector.records().at(0);
  REQUIRE(fto.side == -1);
  CHECK_THAT(0.5 * (fto.a_m.y() + fto.b_m.y()), WithinAbs(1.0 + config.side_offset_m, 1e-12));
}

TEST_CASE("the FTO vanishes after t_a and the next follows t_s later", "[controllers][fto]") {
  FtoConfig config;
  FtoInjector injector(config, 0.25, 0.24, 1);
  for (int k = 0; k < 20 * 40; ++k) {
    RangeScan scan = empty_scan();
    injector.apply({k / 20.0, {1, 1, 0}, {11, 1}}, scan);
  }
  REQUIRE(injector.records().size() >= 2);
  CHECK_THAT(injector.records()[1].tau_s, WithinAbs(11.54 + 2.236 + 9.38, 1e-9));
}

TEST_CASE("scripted FTOs are fixed polygons with their own times", "[controllers][fto]") {
  FtoConfig config;
  config.source = FtoSourceKind::scripted;
  config.scripted = {{{{2, 2}, {6, 2}, {6, 6}, {2, 6}}, 0.0, 20.0}};
  FtoInjector injector(config, 0.25, 0.24, 1);
  RangeScan scan = empty_scan();
  injector.apply({1.0, {1.7, 4, 0}, {7.4, 4}}, scan);
  CHECK_THAT(scan.range_m[ahead(scan)], WithinAbs(0.3, 1e-9));
  RangeScan later = empty_scan();
  injector.apply({20.0, {1.7, 4, 0}, {7.4, 4}}, later);
  CHECK(later.range_m[ahead(later)] == 0.5);
}
