#include "sim/metrics/method_aware.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "sim/metrics/statistics.hpp"

namespace protean::sim::metrics {

namespace {

double frac(double v) { return v - std::floor(v); }
Eigen::Vector2d frac(const Eigen::Vector2d& v) { return {frac(v.x()), frac(v.y())}; }
/// Into [-1/2, 1/2).
Eigen::Vector2d wrap(const Eigen::Vector2d& v) { return v - (v.array() + 0.5).floor().matrix(); }

double unit(double value, const Eigen::Vector2d& range) {
  return std::clamp((value - range.x()) / (range.y() - range.x()), 0.0, 1.0);
}

struct Predictions {
  std::array<std::vector<double>, kMaxObservedFtos> error_s;
  std::array<std::vector<double>, kMaxObservedFtos> place_error_m;  ///< where the start is known
  std::array<std::vector<double>, kMaxObservedFtos> side_right;     ///< 1 or 0 per prediction
  std::vector<double> blind_s;
};

struct Truth {
  double appear_s = 0.0;
  int side = 0;
  Eigen::Vector2d centre_m{0.0, 0.0};
};

/// For each observed FTO j from the kMaxObservedFtos-th on, the prediction of the next
/// appearance after the last k observations, against the first true appearance after
/// the true vanishing of FTO j's match (`truth_after`).
Predictions predict(const MethodAwareSettings& settings, const std::vector<ObservedFto>& observed,
                    const std::vector<std::optional<Truth>>& true_next, const std::vector<Dodge>* dodges = nullptr) {
  Predictions out;
  std::vector<Eigen::Vector2d> states;
  for (std::size_t j = 1; j < observed.size(); ++j) {
    const double t_s = observed[j].appear_s - observed[j - 1].vanish_s;
    const double t_a = observed[j].vanish_s - observed[j].appear_s;
    states.emplace_back(unit(t_s, settings.t_s_range_s), unit(t_a, settings.t_a_range_s));
    if (states.size() < static_cast<std::size_t>(kMaxObservedFtos) || !true_next[j]) continue;
    const double truth = true_next[j]->appear_s;
    for (int k = 1; k <= kMaxObservedFtos; ++k) {
      const std::vector<Eigen::Vector2d> last(states.end() - k, states.end());
      const Eigen::Vector2d next = cat_map_step(fit_cat_map_state(last));
      const double predicted = observed[j].vanish_s + settings.t_s_range_s.x() +
                               (settings.t_s_range_s.y() - settings.t_s_range_s.x()) * next.x();
      out.error_s[static_cast<std::size_t>(k - 1)].push_back(std::abs(predicted - truth));
      const double digit = 1024.0 * next.x() - std::floor(1024.0 * next.x());
      const int side = digit < 0.5 ? 1 : -1;
      out.side_right[static_cast<std::size_t>(k - 1)].push_back(side == true_next[j]->side ? 1.0 : 0.0);
      if (dodges && settings.waypoints_m.size() >= 2) {
        const Dodge& d = (*dodges)[j];
        const auto [at, heading] = along_patrol(settings.waypoints_m, d.end_position_m, d.end_goal,
                                                settings.cruise_speed_mps, std::max(0.0, predicted - d.end_s));
        const Eigen::Vector2d place = at + settings.appear_distance_m * heading;
        out.place_error_m[static_cast<std::size_t>(k - 1)].push_back((place - true_next[j]->centre_m).norm());
      }
    }
    const double blind = observed[j].vanish_s + 0.5 * (settings.t_s_range_s.x() + settings.t_s_range_s.y());
    out.blind_s.push_back(std::abs(blind - truth));
  }
  return out;
}

}  // namespace

std::pair<Eigen::Vector2d, Eigen::Vector2d> along_patrol(const std::vector<Eigen::Vector2d>& waypoints_m,
                                                         const Eigen::Vector2d& position_m, std::size_t goal,
                                                         double speed_mps, double duration_s) {
  Eigen::Vector2d at = position_m;
  double left_m = speed_mps * duration_s;
  const std::size_t n = waypoints_m.size();
  Eigen::Vector2d heading(1.0, 0.0);
  for (std::size_t legs = 0; legs < 4 * n + 4 && n >= 2; ++legs, goal = (goal + 1) % n) {
    const Eigen::Vector2d leg = waypoints_m[goal % n] - at;
    const double length = leg.norm();
    if (length > 1e-12) heading = leg / length;
    if (left_m <= length) return {at + heading * left_m, heading};
    left_m -= length;
    at = waypoints_m[goal % n];
  }
  return {at, heading};
}

Eigen::Vector2d cat_map_step(const Eigen::Vector2d& state) {
  return frac(Eigen::Vector2d(state.x() + state.y(), state.x() + 2.0 * state.y()));
}

Eigen::Vector2d fit_cat_map_state(const std::vector<Eigen::Vector2d>& states, double consistency) {
  if (states.empty()) return {0.0, 0.0};
  const Eigen::Matrix2d inverse{{2.0, -1.0}, {-1.0, 1.0}};  // A^-1
  // A^-m for m = 0..size-1.
  std::vector<Eigen::Matrix2d> back{Eigen::Matrix2d::Identity()};
  while (back.size() < states.size()) back.push_back(inverse * back.back());
  auto observed = [&](std::size_t m) { return states[states.size() - 1 - m]; };
  auto fit = [&](std::size_t used, Eigen::Vector2d s) {
    for (int iteration = 0; iteration < 3; ++iteration) {
      Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
      Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
      for (std::size_t m = 0; m < used; ++m) {
        normal += back[m].transpose() * back[m];
        rhs += back[m].transpose() * wrap(observed(m) - frac(back[m] * s));
      }
      s += normal.ldlt().solve(rhs);
    }
    return s;
  };
  Eigen::Vector2d s = observed(0);
  for (std::size_t used = 2; used <= states.size(); ++used) {
    const Eigen::Vector2d residual = wrap(observed(used - 1) - frac(back[used - 1] * s));
    if (residual.cwiseAbs().maxCoeff() > consistency) break;
    s = fit(used, s);
  }
  return frac(s);
}

MethodAwareReport method_aware_report(const MethodAwareSettings& settings, const std::vector<Dodge>& dodges,
                                      const std::vector<controllers::FtoRecord>& ftos) {
  MethodAwareReport report;
  report.ftos = static_cast<std::int64_t>(ftos.size());
  report.dodges = static_cast<std::int64_t>(dodges.size());
  std::vector<ObservedFto> truth;
  for (const auto& f : ftos) truth.push_back({f.placed_s, f.placed_s + f.t_a, controllers::side_number(f.side_drawn)});
  std::vector<Eigen::Vector2d> centres;
  for (const auto& f : ftos) centres.push_back(0.5 * (f.a_m + f.b_m));
  std::vector<ObservedFto> inferred;
  for (const auto& d : dodges) inferred.push_back({d.onset_s - settings.onset_lag_s, d.end_s - settings.end_lag_s});

  // Each dodge to the FTO whose appearance is nearest its inferred one, within match_s.
  std::vector<std::optional<std::size_t>> match(inferred.size());
  std::vector<bool> matched_fto(truth.size(), false);
  std::vector<double> appear_errors, vanish_errors, onset_lags, end_lags;
  std::size_t first = 0;
  for (std::size_t i = 0; i < inferred.size(); ++i) {
    while (first < truth.size() && truth[first].appear_s < inferred[i].appear_s - settings.match_s) ++first;
    std::optional<std::size_t> best;
    for (std::size_t f = first; f < truth.size() && truth[f].appear_s <= inferred[i].appear_s + settings.match_s; ++f) {
      if (!best ||
          std::abs(truth[f].appear_s - inferred[i].appear_s) < std::abs(truth[*best].appear_s - inferred[i].appear_s)) {
        best = f;
      }
    }
    if (!best) continue;
    match[i] = best;
    matched_fto[*best] = true;
    appear_errors.push_back(std::abs(inferred[i].appear_s - truth[*best].appear_s));
    vanish_errors.push_back(std::abs(inferred[i].vanish_s - truth[*best].vanish_s));
    onset_lags.push_back(dodges[i].onset_s - truth[*best].appear_s);
    end_lags.push_back(dodges[i].end_s - truth[*best].vanish_s);
  }
  if (!truth.empty()) {
    report.recall = static_cast<double>(std::count(matched_fto.begin(), matched_fto.end(), true)) /
                    static_cast<double>(truth.size());
  }
  if (!inferred.empty())
    report.precision = static_cast<double>(appear_errors.size()) / static_cast<double>(inferred.size());
  report.appear_error_median_s = quantile(appear_errors, 0.5);
  report.vanish_error_median_s = quantile(vanish_errors, 0.5);
  report.onset_lag_median_s = quantile(onset_lags, 0.5);
  report.end_lag_median_s = quantile(end_lags, 0.5);

  // The truth to predict after observation j: the first FTO to appear after the true
  // vanishing of the FTO observed (for a dodge matched to none, after its inferred one).
  auto next_after = [&](double t_s) -> std::optional<Truth> {
    const auto it = std::upper_bound(truth.begin(), truth.end(), t_s,
                                     [](double t, const ObservedFto& f) { return t < f.appear_s; });
    return it == truth.end()
               ? std::nullopt
               : std::optional(Truth{it->appear_s, it->side, centres[static_cast<std::size_t>(it - truth.begin())]});
  };
  std::vector<std::optional<Truth>> inferred_next(inferred.size());
  for (std::size_t i = 0; i < inferred.size(); ++i) {
    inferred_next[i] = next_after(match[i] ? truth[*match[i]].vanish_s : inferred[i].vanish_s);
  }
  std::vector<std::optional<Truth>> recorded_next(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) recorded_next[f] = next_after(truth[f].vanish_s);

  const Predictions from_dodges = predict(settings, inferred, inferred_next, &dodges);
  const Predictions from_records = predict(settings, truth, recorded_next);
  for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxObservedFtos); ++k) {
    report.inferred_median_s[k] = quantile(from_dodges.error_s[k], 0.5);
    report.inferred_p90_s[k] = quantile(from_dodges.error_s[k], 0.9);
    report.recorded_median_s[k] = quantile(from_records.error_s[k], 0.5);
    report.recorded_p90_s[k] = quantile(from_records.error_s[k], 0.9);
    report.inferred_side_right[k] = mean(from_dodges.side_right[k]);
    report.inferred_place_median_m[k] = quantile(from_dodges.place_error_m[k], 0.5);
    report.recorded_side_right[k] = mean(from_records.side_right[k]);
  }
  report.blind_median_s = quantile(from_records.blind_s, 0.5);
  report.blind_p90_s = quantile(from_records.blind_s, 0.9);
  return report;
}

}  // namespace protean::sim::metrics
