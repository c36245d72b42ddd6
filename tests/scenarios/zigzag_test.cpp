// The zig-zag the method exists for: while an FTO is active the robot keeps
// moving near its cruise speed and dodges sideways off the line it was driving along,
// measured from trajectory.csv (not from the run's own summary), on one lap of each
// paper world.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {

struct Dodge {
  double speed_sum_mps = 0.0;
  int samples = 0;
  test::TrajectoryRow first{}, last{};
};

double median(std::vector<double> values) {
  REQUIRE_FALSE(values.empty());
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void check_zigzag(const std::string& world) {
  INFO(world);
  const auto run = test::run_simulation(test::world_file(world, {"mission.laps=1", "output.render=false"}));
  REQUIRE(run.result.status == sim::RunStatus::completed);
  CHECK(run.result.collisions == 0);
  std::map<int, Dodge> dodges;
  for (const auto& r : run.rows) {
    if (r.fto == 0) continue;
    auto& d = dodges[r.fto];
    if (d.samples == 0) d.first = r;
    d.last = r;
    d.speed_sum_mps += r.v_forward_mps;
    ++d.samples;
  }
  REQUIRE(dodges.size() >= 10);
  const double cruise_mps = test::world_file(world).controller.cruise_speed_mps;
  std::vector<double> speed_ratios, sideways_m;
  int dodged = 0;
  int on_chosen_side = 0;
  for (const auto& [index, d] : dodges) {
    speed_ratios.push_back(d.speed_sum_mps / d.samples / cruise_mps);
    // Off the line driven when the FTO appeared, when it vanished (+ left).
    const double dx = d.last.x_m - d.first.x_m;
    const double dy = d.last.y_m - d.first.y_m;
    const double signed_m = std::cos(d.first.yaw_rad) * dy - std::sin(d.first.yaw_rad) * dx;
    sideways_m.push_back(std::abs(signed_m));
    // The tie rule's side (ftos.csv column 6) is the side the robot takes, where it dodges.
    REQUIRE(index >= 1);
    REQUIRE(static_cast<std::size_t>(index) <= run.ftos.size());
    // ftos.csv's own account of the response (columns 13-14) is the same one, within what
    // sampling a tick apart allows (the run observes before the command, the rows after
    // the step; an FTO of 0.3 s has 6 samples).
    const auto& fto_row = run.ftos[static_cast<std::size_t>(index - 1)];
    REQUIRE(fto_row.size() >= 15);
    CHECK_THAT(std::stod(fto_row[12]), Catch::Matchers::WithinAbs(d.speed_sum_mps / d.samples, 0.02));
    CHECK_THAT(std::stod(fto_row[13]), Catch::Matchers::WithinAbs(signed_m, 0.02));
    if (std::abs(signed_m) > 0.05) {
      ++dodged;
      if (signed_m * std::stod(run.ftos[static_cast<std::size_t>(index - 1)][5]) > 0) ++on_chosen_side;
    }
  }
  WARN(world << ": " << on_chosen_side << " of " << dodged << " dodges of over 5 cm on the side the tie rule chose");
  CHECK(on_chosen_side >= 0.75 * dodged);
  const double speed = median(speed_ratios);
  const double sideways = median(sideways_m);
  WARN(world << ": " << dodges.size() << " FTOs, median speed " << speed << " x cruise, median dodge " << sideways
             << " m");
  // What "dodged at cruise speed" means, a threshold of the behaviour rather than a bound
  // on an error: measured 0.94 x cruise and 0.136 m (paper_empty), 0.94 and 0.240 m
  // (paper_obstacles).
  CHECK(speed >= 0.8);
  CHECK(sideways >= 0.10);
}

}  // namespace

TEST_CASE("FTOs are dodged at cruise speed: the paper's empty world", "[scenario][zigzag]") {
  check_zigzag("paper_empty.yaml");
}

TEST_CASE("FTOs are dodged at cruise speed: the paper's world with obstacles", "[scenario][zigzag]") {
  check_zigzag("paper_obstacles.yaml");
}
