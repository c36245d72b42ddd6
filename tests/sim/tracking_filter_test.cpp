#include "sim/metrics/tracking_filter.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/metrics/adversary.hpp"
#include "sim/metrics/filter_sniper.hpp"
#include "sim/metrics/filter_snipers.hpp"

using namespace protean::sim::metrics;
using Catch::Matchers::WithinAbs;

namespace {

AdversaryObserver::Settings sniper_settings() {
  AdversaryObserver::Settings s;
  s.dt_s = 0.05;
  s.lead_steps = {20, 40};
  s.aim_steps = 40;
  s.hit_radius_m = 0.3;
  return s;
}

/// Each model's firing fraction on a path sampled at 20 Hz for `duration_s`, measured with
/// Gaussian noise of `sigma_m` per coordinate (fixed seed).
std::vector<double> firing(const std::function<Eigen::Vector2d(double)>& path, double duration_s, double sigma_m,
                           const FilterNoise& base = {}) {
  std::vector<double> fractions;
  for (const auto model : {FilterModel::kalman_cv, FilterModel::kalman_ca, FilterModel::ekf_ct, FilterModel::imm}) {
    FilterNoise noise = base;
    noise.measurement_m = sigma_m;
    FilterSniper sniper(model, noise, sniper_settings());
    std::mt19937_64 rng(7);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int k = 0; k * 0.05 <= duration_s; ++k) {
      const Eigen::Vector2d p = path(k * 0.05);
      sniper.observe(p, p + sigma_m * Eigen::Vector2d(gauss(rng), gauss(rng)));
    }
    fractions.push_back(sniper.firing_fraction().value_or(-1.0));
  }
  return fractions;
}

}  // namespace

TEST_CASE("a constant-velocity Kalman step worked by hand", "[metrics][adversary][filter]") {
  // One axis, T = 1 s, R = 1 m^2, q = 1 m^2/s^3. Two-point start from z0 = 0, z1 = 1:
  // x = [1, 1], P = [[1, 1], [1, 2]]. Predicted: x = [2, 1], P = F P F' + Q =
  // [[5, 3], [3, 2]] + [[1/3, 1/2], [1/2, 1]] = [[16/3, 7/2], [7/2, 3]]. Measured z2 = 2.5:
  // innovation 0.5, S = 19/3, K = [16/19, 21/38]; x = [2 + 8/19, 1 + 21/76], and the
  // position variance (1 - 16/19) 16/3 = 16/19. The other axis is measured at 0 throughout.
  FilterNoise noise;
  noise.dt_s = 1.0;
  noise.measurement_m = 1.0;
  noise.cv_q = 1.0;
  KalmanCv filter(noise);
  filter.update({0.0, 0.0});
  CHECK_FALSE(filter.ready());
  filter.update({1.0, 0.0});
  REQUIRE(filter.ready());
  filter.update({2.5, 0.0});
  const Motion m = filter.forecast().motion[0];
  CHECK_THAT(m.p_m.x(), WithinAbs(2.0 + 8.0 / 19.0, 1e-12));
  CHECK_THAT(m.v_mps.x(), WithinAbs(1.0 + 21.0 / 76.0, 1e-12));
  CHECK_THAT(m.p_m.y(), WithinAbs(0.0, 1e-12));
  // The forecast is straight on: 2 s later, 2 velocities on.
  CHECK_THAT(filter.forecast().at(2.0).x(), WithinAbs(2.0 + 8.0 / 19.0 + 2.0 * (1.0 + 21.0 / 76.0), 1e-12));
}

TEST_CASE("the constant-acceleration filter's three-point start reads a parabola exactly",
          "[metrics][adversary][filter]") {
  // x = 1 + 2 t + 1.5 t^2 at T = 0.5 s: z = 1, 2.375, 4.5. Velocity at the third point
  // 2 + 3 (1) = 5, acceleration 3; a measured point on the parabola moves neither.
  FilterNoise noise;
  noise.dt_s = 0.5;
  noise.measurement_m = 0.0;
  KalmanCa filter(noise);
  for (const double t : {0.0, 0.5, 1.0}) filter.update({1.0 + 2.0 * t + 1.5 * t * t, 0.0});
  REQUIRE(filter.ready());
  const Motion m = filter.forecast().motion[0];
  CHECK_THAT(m.v_mps.x(), WithinAbs(5.0, 1e-9));
  CHECK_THAT(m.a_mps2.x(), WithinAbs(3.0, 1e-9));
  filter.update({1.0 + 2.0 * 1.5 + 1.5 * 2.25, 0.0});
  CHECK_THAT(filter.forecast().at(1.0).x(), WithinAbs(1.0 + 2.0 * 2.5 + 1.5 * 6.25, 1e-6));
}

TEST_CASE("on a straight line at constant speed every filter always fires", "[metrics][adversary][filter]") {
  const auto line = [](double t) {
    return Eigen::Vector2d(1.0 + 0.25 * std::cos(0.5) * t, 2.0 + 0.25 * std::sin(0.5) * t);
  };
  for (const double f : firing(line, 120.0, 0.0)) CHECK(f == 1.0);
  // Measured with 2 cm of noise, nearly every aim: the noise moves the velocity estimate.
  for (const double f : firing(line, 120.0, 0.02)) CHECK(f >= 0.99);
}

TEST_CASE("on a steady circle the coordinated turn and the IMM fire where the constant-velocity filter cannot",
          "[metrics][adversary][filter]") {
  // R = 0.3 m at 0.25 m/s (0.833 rad/s): over the 2 s aim the robot turns 1.667 rad, and a
  // straight-on forecast from the exact state is off by R |e^{i 1.667} - 1 - 1.667 i| =
  // 0.3 x 1.285 = 0.385 m at the end (worked by hand), beyond the 0.3 m hit radius.
  const auto circle = [](double t) {
    return Eigen::Vector2d(0.3 * std::cos(0.25 / 0.3 * t), 0.3 * std::sin(0.25 / 0.3 * t));
  };
  const auto exact = firing(circle, 120.0, 0.0);
  INFO("noise-free: cv " << exact[0] << ", ca " << exact[1] << ", ct " << exact[2] << ", imm " << exact[3]);
  CHECK(exact[0] == 0.0);
  CHECK(exact[2] == 1.0);
  CHECK(exact[3] == 1.0);
  const auto noisy = firing(circle, 120.0, 0.02);
  INFO("2 cm noise: cv " << noisy[0] << ", ca " << noisy[1] << ", ct " << noisy[2] << ", imm " << noisy[3]);
  CHECK(noisy[0] < 0.05);
  CHECK(noisy[2] > 0.95);
  CHECK(noisy[3] > 0.95);
}

TEST_CASE("the IMM's model probabilities follow the motion", "[metrics][adversary][filter]") {
  FilterNoise noise;
  noise.measurement_m = 0.01;
  ImmCvCt straight(noise), turning(noise);
  for (int k = 0; k < 400; ++k) {
    const double t = k * 0.05;
    straight.update({0.25 * t, 0.0});
    turning.update({0.3 * std::cos(0.25 / 0.3 * t), 0.3 * std::sin(0.25 / 0.3 * t)});
  }
  INFO("straight " << straight.probabilities()[0] << ", turning " << turning.probabilities()[1]);
  CHECK(straight.probabilities()[0] > 0.5);
  CHECK(turning.probabilities()[1] > 0.5);
  CHECK_THAT(straight.probabilities()[0] + straight.probabilities()[1], WithinAbs(1.0, 1e-12));
}

TEST_CASE("a sniper's firing splits into the run's two parts", "[metrics][adversary][filter]") {
  // On a line for 60 s, then on a tight circle: every aim of the first part hits, none of
  // the second's for the constant-velocity filter.
  FilterSniper sniper(FilterModel::kalman_cv, {}, sniper_settings());
  for (int k = 0; k <= 2400; ++k) {
    const double t = k * 0.05;
    if (k == 1200) sniper.start_second_part();
    const Eigen::Vector2d p =
        t < 60.0 ? Eigen::Vector2d(0.25 * t - 15.0, -0.4)
                 : Eigen::Vector2d(0.4 * std::sin(0.625 * (t - 60.0)), -0.4 * std::cos(0.625 * (t - 60.0)));
    sniper.observe(p, p);
  }
  CHECK(*sniper.part_firing_fraction(0) > 0.95);
  CHECK(*sniper.part_firing_fraction(1) < 0.05);
  CHECK(sniper.firing_fraction().has_value());
}

TEST_CASE("a forecast's path stepped along the arc is its position formula at each step",
          "[metrics][adversary][filter]") {
  Forecast f;
  f.models = 2;
  f.weight = {0.3, 0.7};
  f.motion[0] = Motion{{1.0, 2.0}, {0.2, -0.1}, {0.05, 0.02}, 0.0, false};
  f.motion[1] = Motion{{1.0, 2.0}, {0.2, -0.1}, {0.0, 0.0}, 1.3, true};
  std::vector<Eigen::Vector2d> path(40);
  forecast_path(f, 0.05, path);
  for (int j = 1; j <= 40; ++j) {
    CHECK((path[static_cast<std::size_t>(j - 1)] - f.at(j * 0.05)).norm() < 1e-12);
    CHECK((path[static_cast<std::size_t>(j - 1)] - f.at(j * 0.05)).norm() < stepping_error_bound_m(f, j, 0.05));
  }
  // The interleaved path (no step waiting on the last) gives the same points, within the
  // same bound, for slow and fast turns alike.
  for (const double w : {1e-6, -4.0, 1.3}) {  // the last as it was
    f.motion[1].omega_radps = w;
    std::vector<Eigen::Vector2d> stepped(40), interleaved(40);
    forecast_path(f, 0.05, stepped);
    forecast_path_interleaved(f, 0.05, interleaved);
    for (std::size_t j = 0; j < 40; ++j) {
      INFO("w " << w << ", step " << j + 1);
      CHECK((interleaved[j] - stepped[j]).norm() < stepping_error_bound_m(f, static_cast<int>(j) + 1, 0.05));
      CHECK((interleaved[j] - f.at(static_cast<double>(j + 1) * 0.05)).norm() <
            stepping_error_bound_m(f, static_cast<int>(j) + 1, 0.05));
    }
  }
  // The arc by hand: a quarter turn at 1.3 rad/s from heading -0.4636 rad (v = (0.2, -0.1)),
  // radius |v| / w = 0.17200 m, ends 2 R sin(pi/4) = 0.24324 m from the start.
  const Eigen::Vector2d quarter = f.motion[1].at(std::numbers::pi / 2 / 1.3);
  CHECK_THAT((quarter - Eigen::Vector2d(1.0, 2.0)).norm(),
             WithinAbs(2.0 * std::hypot(0.2, 0.1) / 1.3 * std::sin(std::numbers::pi / 4), 1e-12));
}

TEST_CASE("a self-tuned sniper keeps the multiplier that fired most on the first part and is scored on the second",
          "[metrics][adversary][filter]") {
  // First part on a line, where every multiplier always fires: the tie goes to the grid's
  // first (the least noise). Second part on a circle; the score is that multiplier's own
  // firing there, as a lone sniper with its noises fed the same positions gets it.
  const auto settings = sniper_settings();
  FilterSnipers snipers(settings, 0.0, 1);
  FilterNoise noise;
  noise.dt_s = settings.dt_s;
  noise.measurement_m = 0.0;
  FilterSniper lone(FilterModel::imm, scaled_noise(FilterModel::imm, noise, kTuningMultipliers[0]), settings);
  for (int k = 0; k <= 2400; ++k) {
    const double t = k * 0.05;
    if (k == 1200) {
      snipers.start_second_part();
      lone.start_second_part();
    }
    const Eigen::Vector2d p =
        t < 60.0 ? Eigen::Vector2d(0.25 * t - 15.0, -0.4)
                 : Eigen::Vector2d(0.4 * std::sin(0.625 * (t - 60.0)), -0.4 * std::cos(0.625 * (t - 60.0)));
    snipers.observe(p);
    lone.observe(p, p);
  }
  const auto tuned = snipers.tuned(FilterModel::imm);
  REQUIRE(tuned);
  CHECK(tuned->multiplier == kTuningMultipliers[0]);
  CHECK(tuned->first_part_firing == 1.0);
  REQUIRE(tuned->second_part_firing);
  CHECK(*tuned->second_part_firing == *lone.part_firing_fraction(1));
  // Before the second part there is nothing to score.
  FilterSnipers fresh(settings, 0.0, 1);
  CHECK_FALSE(fresh.tuned(FilterModel::imm));
}

TEST_CASE("a filter sniper's firing is every aim window's plain walk, whatever it skips",
          "[metrics][adversary][filter]") {
  // The sniper checks a window's far end first and compares squared distances; its
  // verdicts must be those of walking every step of the forecast path against |d| < r.
  // A path that turns, weaves and stops, seen with noise, so that many windows end near
  // the hit radius, for each model: the sniper's counts against a brute force over the
  // same filter's forecasts.
  const auto settings = sniper_settings();
  const auto path = [](double t) {
    // A zig-zag: sideways at 0.2 m/s, turning back every 3 s (a triangle wave), then a
    // weave on arcs.
    const double phase = std::fmod(t, 6.0);
    const double zig = 0.2 * (phase < 3.0 ? phase : 6.0 - phase);
    return t < 60.0 ? Eigen::Vector2d(0.25 * t, zig)
                    : Eigen::Vector2d(15.0 + 0.25 * (t - 60.0), 0.5 * std::sin(0.9 * (t - 60.0)));
  };
  for (const auto model : {FilterModel::kalman_cv, FilterModel::kalman_ca, FilterModel::ekf_ct, FilterModel::imm}) {
    FilterNoise noise;
    noise.dt_s = settings.dt_s;
    noise.measurement_m = 0.02;
    FilterSniper sniper(model, noise, settings);
    TrackingFilter filter(model, noise);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<Eigen::Vector2d> truth;
    std::vector<std::optional<Forecast>> forecasts;
    for (int k = 0; k <= 2400; ++k) {
      const Eigen::Vector2d p = path(k * 0.05);
      const Eigen::Vector2d z = p + 0.02 * Eigen::Vector2d(gauss(rng), gauss(rng));
      sniper.observe(p, z);
      filter.update(z);
      truth.push_back(p);
      forecasts.push_back(filter.ready() && k >= 2 * kEstimationWindow ? std::optional(filter.forecast())
                                                                       : std::nullopt);
    }
    std::int64_t tries = 0, hits = 0;
    std::vector<Eigen::Vector2d> steps(static_cast<std::size_t>(settings.aim_steps));
    for (std::size_t k = 0; k + static_cast<std::size_t>(settings.aim_steps) < truth.size(); ++k) {
      if (!forecasts[k]) continue;
      ++tries;
      forecast_path(*forecasts[k], settings.dt_s, steps);
      bool hit = true;
      for (std::size_t j = 0; j < steps.size() && hit; ++j) hit = (steps[j] - truth[k + 1 + j]).norm() < 0.3;
      hits += hit;
    }
    INFO(to_string(model) << ": " << hits << " of " << tries);
    REQUIRE(tries > 2000);
    CHECK(hits > 0);
    CHECK(hits < tries);
    CHECK(*sniper.firing_fraction() == static_cast<double>(hits) / static_cast<double>(tries));
  }
}
