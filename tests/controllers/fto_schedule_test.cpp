#include "controllers/fto/fto_schedule.hpp"

#include <vector>

#include <catch2/catch.hpp>

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

TEST_CASE("FTOs follow the paper's schedule: eq. 2, one at a time", "[controllers][fto]") {
  FtoSchedule schedule(
      std::make_unique<CatMapSource>(Eigen::Vector2d(0.18, 0.35), Eigen::Vector2d(0, 7), Eigen::Vector2d(0.3, 5)));
  std::vector<ScheduledFto> appeared;
  int active_ticks = 0;
  for (int k = 0; k <= 20 * 3600; ++k) {  // an hour at 20 Hz
    const double t = k / 20.0;
    const auto change = schedule.update(t);
    if (change.appeared) {
      appeared.push_back(*change.appeared);
      CHECK(change.appeared->tau_s <= t);
      CHECK(t - change.appeared->tau_s < 0.05 + 1e-12);  // appears on the first tick after tau
    }
    if (schedule.active()) ++active_ticks;
  }
  REQUIRE(appeared.size() > 100);
  double sum = 0.0;  // eq. 2: tau_j = t_s,j + sum_{k<j} (t_s,k + t_a,k)
  for (std::size_t j = 0; j < appeared.size(); ++j) {
    CHECK(appeared[j].index == static_cast<std::int64_t>(j + 1));
    CHECK_THAT(appeared[j].tau_s, WithinAbs(appeared[j].times.t_s + sum, 1e-9));
    sum += appeared[j].times.t_s + appeared[j].times.t_a;
    if (j > 0) CHECK(appeared[j].tau_s >= appeared[j - 1].end_s());  // never two at once
  }
  CHECK(active_ticks > 0);
}
