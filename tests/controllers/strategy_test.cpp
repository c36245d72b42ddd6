// The strategies other than the paper's FTOs: additional waypoints worked by hand from the
// formulas, the turnback rule's visit bound, speed modulation and heading jitter.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/mission/patrol_mission.hpp"
#include "controllers/strategy/additional_waypoints.hpp"
#include "controllers/strategy/fto_strategy.hpp"
#include "controllers/strategy/heading_jitter.hpp"
#include "controllers/strategy/random_turnback.hpp"
#include "controllers/strategy/speed_modulation.hpp"

using namespace protean::controllers;
using Catch::Detail::Approx;

namespace {
AwgSettings wide_open(double lambda_m, double budget_pct) {
  AwgSettings s;
  s.spacing_m = 2.0;
  s.lambda_m = lambda_m;
  s.budget_pct = budget_pct;
  s.workspace = {{-20.0, -20.0}, {20.0, 20.0}};
  s.margin_m = 0.5;
  return s;
}
}  // namespace

TEST_CASE("additional waypoints reproduce the side worked by hand", "[strategy][awg]") {
  // Side (1,1) -> (1,11): d = 10, M = round(10 / 2) - 1 = 4, w = 2, u = (0,1), n = (-1,0).
  // Cat map from (0.18, 0.35): (0.53, 0.88), (0.41, 0.29), (0.70, 0.99), (0.69, 0.68).
  // Q_j = P + (j + (x_j - 0.5) / 2) w u + lambda (2 y_j - 1) n with lambda = 1:
  //   Q1 = (1 - 0.76, 1 + 2.03) = (0.24, 3.03)    Q2 = (1 + 0.42, 1 + 3.91) = (1.42, 4.91)
  //   Q3 = (1 - 0.98, 1 + 6.20) = (0.02, 7.20)    Q4 = (1 - 0.36, 1 + 8.19) = (0.64, 9.19)
  // Path P Q1 .. Q4 P' = 2.1676 + 2.2196 + 2.6841 + 2.0844 + 1.8455 = 11.0012 m, within the
  // 25 % budget: no scaling.
  Eigen::Vector2d state(0.18, 0.35);
  const auto q = additional_waypoints({1.0, 1.0}, {1.0, 11.0}, state, wide_open(1.0, 25.0));
  REQUIRE(q.size() == 4);
  const std::vector<Eigen::Vector2d> expected{{0.24, 3.03}, {1.42, 4.91}, {0.02, 7.20}, {0.64, 9.19}};
  for (std::size_t j = 0; j < 4; ++j) {
    CHECK(q[j].x() == Approx(expected[j].x()).margin(1e-9));
    CHECK(q[j].y() == Approx(expected[j].y()).margin(1e-9));
  }
  CHECK(state.x() == Approx(0.69).margin(1e-12));  // stepped once per waypoint
  CHECK(state.y() == Approx(0.68).margin(1e-12));

  SECTION("a tighter budget scales every sideways offset by one factor to meet it exactly") {
    Eigen::Vector2d again(0.18, 0.35);
    const auto tight = additional_waypoints({1.0, 1.0}, {1.0, 11.0}, again, wide_open(1.0, 5.0));
    REQUIRE(tight.size() == 4);
    double length = 0.0;
    Eigen::Vector2d at(1.0, 1.0);
    for (const auto& p : tight) {
      length += (p - at).norm();
      at = p;
    }
    length += (Eigen::Vector2d(1.0, 11.0) - at).norm();
    CHECK(length == Approx(10.5).margin(1e-9));
    const double k = (1.0 - tight[0].x()) / 0.76;
    CHECK(k > 0.0);
    CHECK(k < 1.0);
    for (std::size_t j = 0; j < 4; ++j) {
      CHECK(tight[j].y() == Approx(expected[j].y()).margin(1e-9));  // along the side: unchanged
      CHECK(1.0 - tight[j].x() == Approx(k * (1.0 - expected[j].x())).margin(1e-9));
    }
  }
  SECTION("extra waypoints keep the margin inside the workspace") {
    AwgSettings s = wide_open(1.0, 25.0);
    s.workspace = {{0.0, 0.0}, {12.0, 12.0}};
    Eigen::Vector2d again(0.18, 0.35);
    const auto kept = additional_waypoints({1.0, 1.0}, {1.0, 11.0}, again, s);
    CHECK(kept[0].x() == Approx(0.5));  // 0.24 was 0.24 m from the border
    CHECK(kept[1].x() == Approx(1.42));
    CHECK(kept[2].x() == Approx(0.5));
    CHECK(kept[3].x() == Approx(0.64));
  }
}

TEST_CASE("the additional-waypoints strategy steers through its waypoints, then to the goal", "[strategy][awg]") {
  AdditionalWaypoints awg(wide_open(1.0, 25.0), {0.18, 0.35}, 0.3);
  awg.on_goal(1, {1.0, 11.0}, {1.0, 1.0}, 0.0);
  FilterContext context;
  context.goal_m = {1.0, 11.0};
  context.pose = {1.0, 1.0, M_PI / 2};
  CHECK(awg.steer_goal(context).isApprox(Eigen::Vector2d(0.24, 3.03), 1e-9));
  context.pose = {0.3, 3.0, M_PI / 2};  // within 0.3 m of Q1
  CHECK(awg.steer_goal(context).isApprox(Eigen::Vector2d(1.42, 4.91), 1e-9));
  context.avoiding = true;  // going round a real obstacle: the current one is dropped, once
  CHECK(awg.steer_goal(context).isApprox(Eigen::Vector2d(0.02, 7.20), 1e-9));
  CHECK(awg.steer_goal(context).isApprox(Eigen::Vector2d(0.02, 7.20), 1e-9));
  context.avoiding = false;
  context.pose = {1.0, 9.5, M_PI / 2};  // past Q3 and Q4 along the side
  CHECK(awg.steer_goal(context) == context.goal_m);
}

TEST_CASE("random turnback visits every waypoint within its bound over 1000 decisions", "[strategy][turnback]") {
  for (const std::size_t n : {3u, 4u, 7u}) {
    for (const double p : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      TurnbackRoute route(p, 42);
      std::vector<std::size_t> last_visit(n, 0);
      std::size_t longest = 0, at = 0;
      for (std::size_t arrival = 1; arrival <= 1000; ++arrival) {
        const std::size_t next = route.next(at, n);
        CHECK((next == (at + 1) % n || next == (at + n - 1) % n));
        at = next;
        longest = std::max(longest, arrival - last_visit[at]);
        last_visit[at] = arrival;
      }
      for (std::size_t w = 0; w < n; ++w) longest = std::max(longest, 1001 - last_visit[w] - 1);
      INFO("n " << n << ", p " << p);
      CHECK(longest <= TurnbackRoute::visit_bound(n));
      if (p == 0.0) {
        CHECK(route.turnbacks() == 0);
        CHECK(longest == n);  // the contour: every waypoint once a lap
      } else {
        CHECK(route.turnbacks() > 0);
      }
    }
  }
}

TEST_CASE("with turnbacks a lap closes only once every waypoint was visited", "[strategy][turnback]") {
  // A route scripted to go 0 -> 1 -> 0 -> 3 -> 2 -> 1 -> 0: the first return to 0 (at 20 s)
  // is not a lap, the second (at 60 s) is.
  struct Scripted final : RoutePolicy {
    std::vector<std::size_t> order{0, 3, 2, 1, 0, 1};
    std::size_t k = 0;
    std::size_t next(std::size_t, std::size_t) override { return order[k++]; }
  } scripted;
  MissionConfig config;
  config.laps = 2;
  PatrolMission mission(config, {1.0, 1.0});
  mission.set_route(&scripted);
  double t = 0.0;
  for (int i = 0; i < 6; ++i) {
    t += 10.0;
    REQUIRE(mission.update(mission.goal_m(), t));
  }
  REQUIRE(mission.laps_completed() == 1);
  CHECK(mission.laps().front().end_s == Approx(60.0));
}

TEST_CASE("speed modulation holds cat-map speeds within their bounds", "[strategy][speed]") {
  SpeedModulation speed(0.5, {2.0, 20.0}, {0.18, 0.35});
  FilterContext context;
  // First hold: state (0.53, 0.88): 2 + 18 * 0.53 = 11.54 s at f = 1 - 0.5 * 0.88 = 0.56.
  context.t_s = 0.0;
  const DriveCommand shaped = speed.shape(context, {0.25, 0.4});
  CHECK(shaped.v_mps == Approx(0.25 * 0.56));
  CHECK(shaped.omega_radps == Approx(0.4 * 0.56));
  context.t_s = 11.5;
  CHECK(speed.shape(context, {0.25, 0.0}).v_mps == Approx(0.25 * 0.56));
  // Second: (0.41, 0.29) from 11.54 s: f = 1 - 0.5 * 0.29 = 0.855.
  context.t_s = 11.6;
  CHECK(speed.shape(context, {0.25, 0.0}).v_mps == Approx(0.25 * 0.855));
}

TEST_CASE("heading jitter turns the goal about the robot for a while, then lets go", "[strategy][jitter]") {
  HeadingJitter jitter(M_PI / 4, {2.0, 2.0}, {1.0, 1.0}, 7, {{-50.0, -50.0}, {50.0, 50.0}});
  FilterContext context;
  context.goal_m = {10.0, 0.0};
  context.t_s = 1.0;
  CHECK(jitter.steer_goal(context) == context.goal_m);
  context.t_s = 2.0;  // the first offset: 45 deg to one side, from the robot at the origin
  const Eigen::Vector2d turned = jitter.steer_goal(context);
  CHECK(turned.norm() == Approx(10.0));
  CHECK(std::abs(std::atan2(turned.y(), turned.x())) == Approx(M_PI / 4));
  context.t_s = 3.0;  // it lasts 1 s
  CHECK(jitter.steer_goal(context) == context.goal_m);
}

TEST_CASE("the fto strategy's intensity scales the FTO rate", "[strategy][fto]") {
  FtoConfig fto;
  StrategyConfig strategy;
  CHECK(fto_config_for(strategy, fto).t_s_range_s == fto.t_s_range_s);
  strategy.intensity = 0.5;
  CHECK(fto_config_for(strategy, fto).t_s_range_s.isApprox(Eigen::Vector2d(4.0, 40.0)));
  strategy.intensity = 0.0;
  CHECK_FALSE(fto_config_for(strategy, fto).enabled);
  CHECK_FALSE(perturbs(strategy, fto));
  strategy = {};
  strategy.name = "none";
  CHECK_FALSE(perturbs(strategy, fto));
  strategy.name = "heading_jitter";
  CHECK(perturbs(strategy, fto));
}
