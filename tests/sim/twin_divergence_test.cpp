#include "sim/metrics/twin_divergence.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

TEST_CASE("twins part where their FTOs and paths first differ, worked by hand", "[metrics][sensitivity]") {
  // FTO 2 differs by 1e-6 s (differs, not diverged), FTO 3 by 0.2 s (diverged; tick 0.05 s).
  const std::vector<DrawnFto> a{{5.0, 1.0, 5.0}, {7.0, 2.0, 13.0}, {4.0, 1.5, 19.0}, {6.0, 1.0, 26.5}};
  const std::vector<DrawnFto> b{{5.0, 1.0, 5.0}, {7.000001, 2.0, 13.0}, {4.2, 1.5, 19.0}, {9.0, 1.0, 26.5}};
  // The paths: b drifts away 0.07 m per second from t = 18 s: 0.3 m apart after 22.29 s.
  std::vector<double> t;
  std::vector<Eigen::Vector2d> pa, pb;
  for (int k = 0; k <= 600; ++k) {
    t.push_back(0.05 * k);
    pa.emplace_back(0.25 * t.back(), 0.0);
    pb.emplace_back(0.25 * t.back(), std::max(0.0, 0.07 * (t.back() - 18.0)));
  }
  const auto d = twin_divergence(t, pa, pb, a, b, 0.3, 0.05);
  CHECK(*d.first_fto_differs == 2);
  CHECK(*d.first_fto_diverged == 3);
  CHECK_THAT(*d.separated_s, WithinAbs(22.30, 1e-9));  // the first sample past 0.3 m (22.25: 0.2975 m)
  CHECK(*d.ftos_before_separation == 3);               // FTOs placed at 5, 13 and 19 s
  const auto same = twin_divergence(t, pa, pa, a, a, 0.3, 0.05);
  CHECK_FALSE(same.first_fto_differs);
  CHECK_FALSE(same.separated_s);
}

TEST_CASE("an error in the seed takes ln(delta / epsilon) / ln 2.618 FTOs to grow past delta",
          "[metrics][sensitivity]") {
  // 2.618^k: one decade takes ln 10 / ln 2.618 = 2.3925 FTOs.
  CHECK_THAT(ftos_until_divergence(1e-9, 1e-3) - ftos_until_divergence(1e-8, 1e-3), WithinAbs(2.3925, 1e-4));
  CHECK_THAT(ftos_until_divergence(1e-3, 1e-3), WithinAbs(0.0, 1e-12));
  CHECK_THAT(std::log(kCatMapStretch), WithinAbs(0.9624, 1e-4));
}
