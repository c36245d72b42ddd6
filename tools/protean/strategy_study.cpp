#include "tools/protean/strategy_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

std::optional<double> summary_metric(const nlohmann::ordered_json& summary, const char* key) {
  const auto metrics = summary.find("metrics");
  if (metrics == summary.end() || !metrics->is_object()) return std::nullopt;
  const auto it = metrics->find(key);
  if (it == metrics->end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

}  // namespace

std::string adversary_name(Adversary adversary) {
  switch (adversary) {
    case Adversary::ambusher:
      return "ambusher";
    case Adversary::imm_sniper:
      return "imm_sniper";
    case Adversary::method_aware:
      return "method_aware";
    case Adversary::idleness:
      return "idleness";
  }
  return "";
}

std::string adversary_label(Adversary adversary) {
  switch (adversary) {
    case Adversary::ambusher:
      return "learning ambusher: hit probability, weakest section, out-of-sample";
    case Adversary::imm_sniper:
      return "IMM tracking-filter sniper: firing share";
    case Adversary::method_aware:
      return "method-aware adversary: skill predicting the next FTO";
    case Adversary::idleness:
      return "penetrator: worst idleness / the fixed patrol's";
  }
  return "";
}

std::optional<double> run_success(const nlohmann::ordered_json& summary, Adversary adversary) {
  switch (adversary) {
    case Adversary::ambusher:
      return summary_metric(summary, "ambush_hit_weakest_out_of_sample");
    case Adversary::imm_sniper:
      return summary_metric(summary, "firing_fraction_imm");
    case Adversary::method_aware: {
      const auto error = summary_metric(summary, "aware_next_error_median_s_k5");
      const auto blind = summary_metric(summary, "blind_next_error_median_s");
      if (!error || !blind || *blind <= 0.0) return std::nullopt;
      return std::max(0.0, 1.0 - *error / *blind);
    }
    case Adversary::idleness:
      return summary_metric(summary, "idleness_worst_s");
  }
  return std::nullopt;
}

std::string StudyPoint::label() const { return strategy == "none" ? strategy : strategy + " " + number(intensity); }

std::vector<StudyPoint> study_points(const std::vector<StudyRun>& runs, std::int64_t laps_wanted) {
  std::vector<StudyPoint> points;
  std::vector<std::map<Adversary, std::vector<double>>> values;
  std::vector<std::vector<double>> laps;
  for (const auto& run : runs) {
    auto it = std::find_if(points.begin(), points.end(), [&](const StudyPoint& p) {
      return p.strategy == run.strategy && (run.strategy == "none" || p.intensity == run.intensity);
    });
    if (it == points.end()) {
      StudyPoint point;
      point.strategy = run.strategy;
      point.intensity = run.strategy == "none" ? 0.0 : run.intensity;
      points.push_back(point);
      values.emplace_back();
      laps.emplace_back();
      it = points.end() - 1;
    }
    const auto i = static_cast<std::size_t>(it - points.begin());
    ++it->runs;
    const bool completed = run.summary.value("status", "") == "completed" &&
                           run.summary.value("laps_completed", std::int64_t{0}) >= laps_wanted;
    if (!completed) continue;  // a run that failed its mission is counted, not scored
    ++it->completed;
    if (const auto lap = summary_metric(run.summary, "mean_lap_s")) laps[i].push_back(*lap);
    for (const Adversary a : kAdversaries) {
      if (const auto v = run_success(run.summary, a)) values[i][a].push_back(*v);
    }
  }
  auto mean = [](const std::vector<double>& v) -> std::optional<double> {
    if (v.empty()) return std::nullopt;
    double sum = 0.0;
    for (const double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].mean_lap_s = mean(laps[i]);
    for (const auto& [a, v] : values[i]) points[i].success[a] = *mean(v);
  }
  // Each strategy's points together, in order of intensity (strategies in first-seen order).
  std::vector<std::string> order;
  for (const auto& p : points) {
    if (std::find(order.begin(), order.end(), p.strategy) == order.end()) order.push_back(p.strategy);
  }
  std::stable_sort(points.begin(), points.end(), [&](const StudyPoint& a, const StudyPoint& b) {
    const auto ia = std::find(order.begin(), order.end(), a.strategy) - order.begin();
    const auto ib = std::find(order.begin(), order.end(), b.strategy) - order.begin();
    return ia != ib ? ia < ib : a.intensity < b.intensity;
  });
  const auto none =
      std::find_if(points.begin(), points.end(), [](const StudyPoint& p) { return p.strategy == "none"; });
  if (none == points.end() || !none->mean_lap_s || !none->success.count(Adversary::idleness)) {
    throw std::invalid_argument(
        "the study needs finished runs of strategy none: they are the reference for the overheads");
  }
  const double none_lap_s = *none->mean_lap_s;
  const double none_idle_s = none->success.at(Adversary::idleness);
  for (auto& p : points) {
    if (p.mean_lap_s) p.overhead_pct = 100.0 * (*p.mean_lap_s / none_lap_s - 1.0);
    if (p.success.count(Adversary::idleness)) p.success[Adversary::idleness] /= none_idle_s;
  }
  for (const Adversary a : kAdversaries) {
    for (auto& p : points) {
      if (!p.overhead_pct || !p.success.count(a)) continue;
      bool dominated = false;
      for (const auto& q : points) {
        if (&q == &p || !q.overhead_pct || !q.success.count(a)) continue;
        const double qx = *q.overhead_pct, px = *p.overhead_pct, qy = q.success.at(a), py = p.success.at(a);
        if (qx <= px && qy <= py && (qx < px || qy < py)) dominated = true;
      }
      p.on_front[a] = !dominated;
    }
  }
  return points;
}

std::optional<StudyPoint> best_within(const std::vector<StudyPoint>& points, Adversary adversary,
                                      double max_overhead_pct) {
  std::optional<StudyPoint> best;
  for (const auto& p : points) {
    // (1e-9: an overhead of exactly the budget, as printed, is within it despite rounding)
    if (!p.overhead_pct || *p.overhead_pct > max_overhead_pct + 1e-9 || !p.success.count(adversary)) continue;
    // The least success; of equals, the cheaper.
    if (!best || p.success.at(adversary) < best->success.at(adversary) ||
        (p.success.at(adversary) == best->success.at(adversary) && *p.overhead_pct < *best->overhead_pct)) {
      best = p;
    }
  }
  return best;
}

std::string strategies_csv(const std::vector<StudyPoint>& points) {
  std::ostringstream csv;
  csv << "strategy,intensity,runs,completed,mean_lap_s,lap_overhead_pct";
  for (const Adversary a : kAdversaries) csv << "," << adversary_name(a);
  for (const Adversary a : kAdversaries) csv << ",front_" << adversary_name(a);
  csv << "\n";
  for (const auto& p : points) {
    csv << p.strategy << "," << number(p.intensity) << "," << p.runs << "," << p.completed << ","
        << (p.mean_lap_s ? number(*p.mean_lap_s) : "") << "," << (p.overhead_pct ? number(*p.overhead_pct) : "");
    for (const Adversary a : kAdversaries) csv << "," << (p.success.count(a) ? number(p.success.at(a)) : "");
    for (const Adversary a : kAdversaries) csv << "," << (p.on_front.count(a) ? (p.on_front.at(a) ? "1" : "0") : "");
    csv << "\n";
  }
  return csv.str();
}

std::string strategies_markdown(const std::vector<StudyPoint>& points, const std::string& heading) {
  std::ostringstream md;
  md << heading << "\n\n"
     << "Each row is one strategy at one intensity, the mean over its runs that completed every lap. Lap time +%: "
        "against strategy none. Success to each adversary (lower is better for the patrol): the learning ambusher's "
        "out-of-sample hit probability at its weakest section; the IMM sniper's firing share; the method-aware "
        "adversary's skill predicting the next FTO's time from the last 5 dodges, 1 - error / blind (strategies "
        "without "
        "FTOs: no entry, docs/metrics.md); the worst idleness of any waypoint over the fixed patrol's. * marks a point "
        "on "
        "that adversary's Pareto front (no point is both cheaper and less successful for it).\n\n"
     << "| strategy | intensity | runs (completed) | lap time +% | ambusher | IMM sniper | method-aware | idleness |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : points) {
    md << "| " << p.strategy << " | " << (p.strategy == "none" ? "" : number(p.intensity)) << " | " << p.runs << " ("
       << p.completed << ") | " << fixed(p.overhead_pct, 1);
    for (const Adversary a : kAdversaries) {
      md << " | ";
      if (!p.success.count(a)) continue;
      md << fixed(p.success.at(a), 3) << (p.on_front.count(a) && p.on_front.at(a) ? " *" : "");
    }
    md << " |\n";
  }
  md << "\n## The least success within a lap-time budget\n\n"
     << "| adversary | at most 10 % | at most 25 % | fto on the front |\n|---|---|---|---|\n";
  for (const Adversary a : kAdversaries) {
    md << "| " << adversary_label(a);
    for (const double budget : {10.0, 25.0}) {
      const auto best = best_within(points, a, budget);
      md << " | "
         << (best ? best->label() + " (" + fixed(best->success.at(a), 3) + ", +" + fixed(best->overhead_pct, 1) + " %)"
                  : "none within");
    }
    std::string on;
    for (const auto& p : points) {
      if (p.strategy == "fto" && p.on_front.count(a) && p.on_front.at(a))
        on += (on.empty() ? "" : ", ") + number(p.intensity);
    }
    md << " | " << (on.empty() ? "no" : "yes (" + on + ")") << " |\n";
  }
  return md.str();
}

}  // namespace protean::tools
