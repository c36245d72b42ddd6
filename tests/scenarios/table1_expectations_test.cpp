// Whole runs of the paper's world checked against what they must be, worked out apart
// from the code under test: the FTO schedule against the distributions of eqs. 4-5, the
// FTO-free lap and its crossing at P against the geometry of the contour and the robot's
// limits. The kinematic engine makes a 40-lap run cost about a second.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/metrics/paper_table1.hpp"
#include "sim/scenario/sweep_spec.hpp"
#include "sim/text/number_format.hpp"
#include "tests/support/run_simulation.hpp"

using namespace protean;

namespace {

/// Mean and the standard error of the mean of a sample.
struct Sample {
  double mean = 0.0;
  double standard_error = 0.0;
};

Sample sample_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  const double variance = squares / static_cast<double>(values.size() - 1);
  return {mean, std::sqrt(variance / static_cast<double>(values.size()))};
}

/// A uniform distribution on [a, b]: its mean and standard deviation.
double uniform_mean(double a, double b) { return 0.5 * (a + b); }
double uniform_sd(double a, double b) { return (b - a) / std::sqrt(12.0); }

const std::vector<std::string> kQuiet{"output.render=false", "metrics.compare_with_fto_free=false",
                                      "physics.engine=kinematic"};

std::vector<std::string> with(std::vector<std::string> sets, const std::vector<std::string>& more) {
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

}  // namespace

TEST_CASE("a 40-lap case-1 run's FTO intervals have the mean eqs. 4-5 give, within three standard errors",
          "[scenario][expectations]") {
  const auto& c = sim::metrics::kPaperTable1[0];
  const auto run = test::run_simulation(test::world_file("paper_empty.yaml", with(kQuiet, {"mission.laps=40"})));
  REQUIRE(run.result.status == sim::RunStatus::completed);
  // ftos.csv: index, t_s, t_a, tau_s (the appearance time eq. 4 gives, which the run's
  // MTBFTO counts), placed_s (the control tick at which it was placed), ...
  std::vector<double> t_s, t_a, intervals;
  for (std::size_t i = 0; i < run.ftos.size(); ++i) {
    t_s.push_back(std::stod(run.ftos[i].at(1)));
    t_a.push_back(std::stod(run.ftos[i].at(2)));
    if (i > 0) intervals.push_back(std::stod(run.ftos[i].at(3)) - std::stod(run.ftos[i - 1].at(3)));
  }
  REQUIRE(intervals.size() > 400);
  // The cat map's x and y, scaled (eqs. 4-5), are uniform on [t_s,min, t_s,max] and
  // [t_a,min, t_a,max]. Each appearance follows the last by its t_a and the next t_s, so
  // the mean interval is (2 + 20)/2 + (0.3 + 2.5)/2 = 12.40 s and its standard deviation
  // sqrt(18^2 + 2.2^2)/sqrt(12) = 5.235 s: over the 570 intervals of 571 FTOs the mean is 12.40 +- 0.219 s
  // (one standard error). Measured: 12.365 s, t_s 10.98 s, t_a 1.38 s.
  const double expected_interval = uniform_mean(c.t_s_min_s, c.t_s_max_s) + uniform_mean(c.t_a_min_s, c.t_a_max_s);
  const double interval_sd = std::hypot(uniform_sd(c.t_s_min_s, c.t_s_max_s), uniform_sd(c.t_a_min_s, c.t_a_max_s));
  const double n = static_cast<double>(intervals.size());
  const Sample measured = sample_of(intervals);
  INFO("mean interval " << measured.mean << " s over " << n << " (expected " << expected_interval << " +- "
                        << interval_sd / std::sqrt(n) << ")");
  CHECK_THAT(measured.mean, Catch::WithinAbs(expected_interval, 3.0 * interval_sd / std::sqrt(n)));
  // The run's own figure is the same mean (first to last appearance over the count).
  CHECK_THAT(run.summary["metrics"]["mtbfto_measured_s"].get<double>(), Catch::WithinAbs(measured.mean, 1e-9));
  // Each draw on its own range, with the mean of its uniform distribution.
  const Sample ts = sample_of(t_s);
  const Sample ta = sample_of(t_a);
  INFO("t_s mean " << ts.mean << ", t_a mean " << ta.mean);
  CHECK_THAT(ts.mean, Catch::WithinAbs(uniform_mean(c.t_s_min_s, c.t_s_max_s),
                                       3.0 * uniform_sd(c.t_s_min_s, c.t_s_max_s) / std::sqrt(n)));
  CHECK_THAT(ta.mean, Catch::WithinAbs(uniform_mean(c.t_a_min_s, c.t_a_max_s),
                                       3.0 * uniform_sd(c.t_a_min_s, c.t_a_max_s) / std::sqrt(n)));
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    // In the open square nothing holds an FTO back: each is placed at the first control
    // tick at or after its time (measured: 0.06 ms to 49.8 ms after).
    const double delay_s = std::stod(run.ftos[i].at(4)) - std::stod(run.ftos[i].at(3));
    CHECK(delay_s >= 0.0);
    CHECK(delay_s < 0.05 + 1e-9);
    CHECK(t_s[i] >= c.t_s_min_s);
    CHECK(t_s[i] <= c.t_s_max_s);
    CHECK(t_a[i] >= c.t_a_min_s);
    CHECK(t_a[i] <= c.t_a_max_s);
  }
}

TEST_CASE("the FTO-free lap: the contour at cruise speed plus the start and the corners, and its crossing at P",
          "[scenario][expectations]") {
  const auto sets = with(kQuiet, {"fto.enabled=false"});
  for (const std::string engine : {"kinematic", "bullet"}) {
    DYNAMIC_SECTION(engine) {
      const auto run =
          test::run_simulation(test::world_file("paper_empty.yaml", with(sets, {"physics.engine=" + engine})));
      REQUIRE(run.result.status == sim::RunStatus::completed);
      const double lap_s = std::stod(run.laps.at(0).at(3));
      const double crossing_m = std::stod(run.laps.at(0).at(4));
      // The contour is 4 x 10 m, 160 s at 0.25 m/s. The start from rest at the 0.5 m/s^2
      // limit costs v / (2 a) = 0.25 s. A corner costs at most the quarter turn at the
      // 1.571 rad/s yaw-rate limit, 1.0 s, had the robot to stop and turn on the spot; it
      // turns on the move and cuts the corner (the goal switches 0.15 m before the
      // waypoint), so less. Hence 160 s <= lap <= 164.25 s: the bound is wide (the lap is
      // 160.9 s on both engines, 0.65 s for the four corners) because the corner's cost
      // is not worked out here, only bounded.
      const double v_mps = 0.25;
      const double contour_s = 40.0 / v_mps;
      const double start_s = v_mps / (2.0 * 0.5);
      const double corner_bound_s = (std::numbers::pi / 2.0) / 1.571;
      INFO(engine << ": lap " << lap_s << " s, crossing at P " << crossing_m << " m");
      CHECK(lap_s >= contour_s);
      CHECK(lap_s <= contour_s + start_s + 4.0 * corner_bound_s);
      // Crossing at P (x = 4 on the side from (11, 1) to (1, 1)): the corner at (11, 1)
      // leaves the robot at most the switch distance plus its turn radius at cruise
      // (0.15 + 0.25 / 1.571 = 0.309 m) off the side, outward; it then heads for (1, 1),
      // so the offset left at x = 4 is at most 0.309 x (4 - 1) / (10.85 - 1) = 0.094 m,
      // outward (y < 1). Measured: 0.0389 m kinematic, 0.0367 m on Bullet.
      const double offset_bound_m = (0.15 + v_mps / 1.571) * 3.0 / 9.85;
      CHECK(crossing_m < 1.0);
      CHECK(1.0 - crossing_m <= offset_bound_m);
      CHECK(run.result.collisions == 0);
    }
  }
}

namespace {

/// A statistic of Table 1 measured over 20 seeds: its mean and the spread between seeds.
struct Reference {
  const char* key;  ///< summary.json's metrics key, or "lap_time_overhead_pct"
  double mean;
  double seed_sd;
};

struct CaseReference {
  int number;
  std::vector<Reference> statistics;
};

}  // namespace

TEST_CASE("Table 1's cases 1 and 8 on the kinematic engine: five seeds agree with the 20-seed reference statistics",
          "[scenario][expectations][reference]") {
  // The references: `protean table1 --engine kinematic --repeat 20` on paper_empty (seeds
  // as table1 draws them, r = 0 ... 19), mean and standard deviation between the seeds,
  // measured at 8743cb0 (the engine stepping at the ticks' rate, exact arcs, swept
  // footprint). Five of those seeds (r = 0 ... 4) must give a mean within three standard
  // errors of the seed spread, 3 sd / sqrt(5), of each reference. That holds while a change
  // moves results by rounding, and fails when it moves a statistic by more than the seeds
  // do. A change that must move these says so in its commit subject and measures the table
  // again. The five seeds gave, case 1: RMSD 0.377 m, MTBFTO 12.31 s, lap overhead 9.56 %,
  // CV firing fraction 0.8449; case 8: 1.134 m, 6.168 s, 54.12 %, 0.6689 (the test prints
  // them when one fails).
  const std::vector<CaseReference> references{
      {1,
       {{"rmsd_m", 0.37368, 0.04609},
        {"mtbfto_measured_s", 12.3621, 0.1636},
        {"lap_time_overhead_pct", 9.604, 0.298},
        {"firing_fraction_cv", 0.84423, 0.00359}}},
      {8,
       {{"rmsd_m", 1.06231, 0.11398},
        {"mtbfto_measured_s", 6.1515, 0.0531},
        {"lap_time_overhead_pct", 53.569, 1.091},
        {"firing_fraction_cv", 0.66963, 0.00381}}},
  };
  const auto common = with(kQuiet, {"mission.laps=40", "fto.source=cat_map"});
  const auto baseline = test::run_simulation(test::world_file("paper_empty.yaml", with(common, {"fto.enabled=false"})));
  REQUIRE(baseline.result.status == sim::RunStatus::completed);
  const double baseline_lap_s = baseline.summary["metrics"]["mean_lap_s"].get<double>();
  constexpr int kSeeds = 5;
  for (const auto& reference : references) {
    const auto& c = sim::metrics::kPaperTable1[static_cast<std::size_t>(reference.number - 1)];
    std::vector<std::vector<double>> values(reference.statistics.size());
    for (int r = 0; r < kSeeds; ++r) {
      const Eigen::Vector2d xy = sim::scenario::shifted_seed_xy({0.18, 0.35}, r);
      const auto run = test::run_simulation(test::world_file(
          "paper_empty.yaml",
          with(common,
               {"fto.t_s_range_s=[" + sim::format_number(c.t_s_min_s) + ", " + sim::format_number(c.t_s_max_s) + "]",
                "fto.t_a_range_s=[" + sim::format_number(c.t_a_min_s) + ", " + sim::format_number(c.t_a_max_s) + "]",
                "fto.seed_xy=[" + sim::format_number(xy.x()) + ", " + sim::format_number(xy.y()) + "]"})));
      REQUIRE(run.result.status == sim::RunStatus::completed);
      CHECK(run.result.collisions == 0);
      const auto& metrics = run.summary["metrics"];
      for (std::size_t i = 0; i < reference.statistics.size(); ++i) {
        const std::string key = reference.statistics[i].key;
        values[i].push_back(key == "lap_time_overhead_pct"
                                ? 100.0 * (metrics["mean_lap_s"].get<double>() / baseline_lap_s - 1.0)
                                : metrics[key].get<double>());
      }
    }
    for (std::size_t i = 0; i < reference.statistics.size(); ++i) {
      const Reference& ref = reference.statistics[i];
      const double mean = sample_of(values[i]).mean;
      const double tolerance = 3.0 * ref.seed_sd / std::sqrt(static_cast<double>(kSeeds));
      INFO("case " << reference.number << " " << ref.key << ": " << mean << " over " << kSeeds << " seeds, reference "
                   << ref.mean << " +- " << tolerance);
      CHECK_THAT(mean, Catch::WithinAbs(ref.mean, tolerance));
    }
  }
}

TEST_CASE("on the FTO-free run the tracking filters fire at least as often as the CV sniper with the same view",
          "[scenario][expectations][filter]") {
  // Both see the exact chassis position (metrics.observer_noise_m defaults to 0): a filter
  // that estimates velocity over all it has seen must not do worse than differencing the
  // last 0.25 s. Left out, and said so in docs/metrics.md: the constant-acceleration
  // filter (its acceleration estimate after each corner carries into its 2 s forecasts:
  // 0.955-0.959 against 0.975), and on the Bullet robot the coordinated turn (the wheel
  // loops' small wobble reads as a turn rate: 0.968, as the CTR sniper's).
  struct Engine {
    std::string name;
    std::vector<std::string> models;
  };
  for (const Engine& engine :
       {Engine{"kinematic", {"kalman_cv", "ekf_ct", "imm"}}, Engine{"bullet", {"kalman_cv", "imm"}}}) {
    const auto run = test::run_simulation(test::world_file(
        "paper_empty.yaml", {"output.render=false", "metrics.compare_with_fto_free=false",
                             "physics.engine=" + engine.name, "mission.laps=10", "fto.enabled=false"}));
    REQUIRE(run.result.status == sim::RunStatus::completed);
    const auto& m = run.summary.at("metrics");
    const double cv = m.at("firing_fraction_cv").get<double>();
    for (const std::string& model : engine.models) {
      for (const std::string suffix : {"", "_tuned"}) {
        const double filter = m.at("firing_fraction_" + model + suffix).get<double>();
        INFO(engine.name << ": " << model << suffix << " " << filter << ", CV sniper " << cv);
        CHECK(filter >= cv);
      }
    }
  }
}
