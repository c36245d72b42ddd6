#include "sim/metrics/agmon_watch.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/geometry/closed_loop.hpp"
#include "controllers/team/agmon_model.hpp"

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

namespace {

// A square of side 2 m: a loop of 8 m, cut into segments of 1 m. Two robots 4 segments
// apart (d = 4), a step of 1 s, an intruder of t = 2 steps.
const std::vector<Eigen::Vector2d> kEightMetreSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
const AgmonGrid kModelGrid{1.0, 1.0, 4, 2};

/// A robot's track at 10 rows a second over [0, 40 s], at arc s(t) on the square.
RobotTrack track_on_square(const std::function<double(double)>& s_of_t) {
  const protean::controllers::geometry::ClosedLoop loop(kEightMetreSquare);
  RobotTrack track;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * 0.1;
    double s = std::fmod(s_of_t(t), 8.0);
    if (s < 0.0) s += 8.0;
    track.push_back({t, loop.point_at(s)});
  }
  return track;
}

std::vector<TeamMoment> moments_every_step(int direction) {
  std::vector<TeamMoment> moments;
  for (int k = 0; k <= 40; ++k) moments.push_back({static_cast<double>(k), direction});
  return moments;
}

}  // namespace

TEST_CASE(
    "agmon watch: a team that always goes on detects the segments its robots reach within t, as the model at p = 1",
    "[metrics][team]") {
  // A at s = t, B at s = 4 + t. From each robot, segment i lies i m ahead; A reaches it
  // at time i, so i = 1, 2 are detected within t = 2 and i = 3, 4 are not (B moves away
  // from 4). PPD = [1, 1, 0, 0].
  const std::vector<RobotTrack> tracks{track_on_square([](double t) { return t; }),
                                       track_on_square([](double t) { return 4 + t; })};
  const auto moments = moments_every_step(+1);
  const auto m = agmon_measured_ppd(kEightMetreSquare, tracks, moments, kModelGrid, 0.0, 40.0);
  REQUIRE(m.ppd.size() == 4);
  CHECK(m.ppd == std::vector<double>{1, 1, 0, 0});
  CHECK(m.weakest_ppd == 0.0);
  CHECK(m.weakest_segment == 3);
  // Moments 0..38 fit their window of 2 s in [0, 40], two robots each.
  CHECK(m.samples == 39 * 2);
  const auto model = protean::controllers::team::penetration_detection({4, 2, 1}, 1.0);
  for (std::size_t i = 0; i < 4; ++i) CHECK_THAT(m.ppd[i], WithinAbs(model[i], 1e-12));
}

TEST_CASE("agmon watch: a team that turns at every step stands still and detects only the segment under B",
          "[metrics][team]") {
  // p = 0, tau = 1: a decision every step, each a turn, so the directions alternate. A
  // stays at 0 and B at 4: only segment 4 (where B stands) is detected. PPD = [0, 0, 0, 1],
  // the model's at p = 0.
  const std::vector<RobotTrack> tracks{track_on_square([](double) { return 0.0; }),
                                       track_on_square([](double) { return 4.0; })};
  std::vector<double> t;
  std::vector<int> after;
  for (int k = 0; k <= 40; ++k) {
    t.push_back(k);
    after.push_back(k % 2 == 0 ? -1 : 1);
  }
  const auto moments = moments_of(t, after);
  REQUIRE(moments[0].direction == 1);
  REQUIRE(moments[1].direction == -1);
  const auto m = agmon_measured_ppd(kEightMetreSquare, tracks, moments, kModelGrid, 0.0, 40.0);
  CHECK(m.ppd == std::vector<double>{0, 0, 0, 1});
  const auto model = protean::controllers::team::penetration_detection({4, 2, 1}, 0.0);
  for (std::size_t i = 0; i < 4; ++i) CHECK_THAT(m.ppd[i], WithinAbs(model[i], 1e-12));
}

TEST_CASE("agmon watch: segments are counted along the moment's direction of travel", "[metrics][team]") {
  // The robots drive backwards (s = -t and 4 - t) while the moments say +: segment i,
  // i m ahead in +, is i m behind A and 4 - i m ahead of B along B's way. B reaches 3 at
  // time 1 and 2 at time 2; A moves away from 1..4. PPD = [0, 1, 1, 0].
  const std::vector<RobotTrack> tracks{track_on_square([](double t) { return -t; }),
                                       track_on_square([](double t) { return 4 - t; })};
  CHECK(agmon_measured_ppd(kEightMetreSquare, tracks, moments_every_step(+1), kModelGrid, 0.0, 40.0).ppd ==
        std::vector<double>{0, 1, 1, 0});
  // Told the truth (direction -1), it is the forward case: [1, 1, 0, 0].
  CHECK(agmon_measured_ppd(kEightMetreSquare, tracks, moments_every_step(-1), kModelGrid, 0.0, 40.0).ppd ==
        std::vector<double>{1, 1, 0, 0});
}

TEST_CASE("agmon watch: the span bounds the moments, nothing to measure is refused", "[metrics][team]") {
  const std::vector<RobotTrack> tracks{track_on_square([](double t) { return t; }),
                                       track_on_square([](double t) { return 4 + t; })};
  // Moments 10..18 fit [10, 20] with their 2 s.
  CHECK(agmon_measured_ppd(kEightMetreSquare, tracks, moments_every_step(+1), kModelGrid, 10.0, 20.0).samples == 9 * 2);
  CHECK_THROWS_AS(agmon_measured_ppd(kEightMetreSquare, tracks, moments_every_step(+1), kModelGrid, 10.0, 11.0),
                  std::invalid_argument);
  CHECK_THROWS_AS(agmon_measured_ppd(kEightMetreSquare, {}, moments_every_step(+1), kModelGrid, 0.0, 40.0),
                  std::invalid_argument);
  CHECK_THROWS_AS(
      agmon_measured_ppd(kEightMetreSquare, tracks, moments_every_step(+1), AgmonGrid{1.0, 1.0, 0, 2}, 0.0, 40.0),
      std::invalid_argument);
}

TEST_CASE("agmon watch: a centre between two rows is interpolated", "[metrics][team]") {
  const RobotTrack track{{0.0, {0, 0}}, {1.0, {2, 0}}, {3.0, {2, 4}}};
  CHECK(centre_at(track, 0.25).isApprox(Eigen::Vector2d(0.5, 0)));
  CHECK(centre_at(track, 2.0).isApprox(Eigen::Vector2d(2, 2)));
  CHECK(centre_at(track, -1.0) == Eigen::Vector2d(0, 0));
  CHECK(centre_at(track, 9.0) == Eigen::Vector2d(2, 4));
}
