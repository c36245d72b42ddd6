#include "tools/protean/team_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "tools/protean/report_text.hpp"

namespace protean::tools {

namespace {

std::optional<double> number_at(const nlohmann::ordered_json& node, const char* key) {
  if (!node.is_object() || !node.contains(key) || !node.at(key).is_number()) return std::nullopt;
  return node.at(key).get<double>();
}

/// The mean of the values present; none without any.
struct Mean {
  double sum = 0.0;
  int count = 0;
  void add(const std::optional<double>& v) {
    if (!v) return;
    sum += *v;
    ++count;
  }
  std::optional<double> value() const { return count > 0 ? std::optional<double>(sum / count) : std::nullopt; }
};

std::string adversary_label(TeamAdversary a) {
  return a == TeamAdversary::random_intruder ? "random-start intruder" : "full-knowledge intruder";
}

}  // namespace

std::string TeamPoint::label() const { return strategy + (fto ? " + FTOs" : ""); }

std::vector<TeamPoint> team_points(const std::vector<TeamStudyRun>& runs) {
  std::vector<std::string> strategies;
  for (const auto& r : runs) {
    if (std::find(strategies.begin(), strategies.end(), r.strategy) == strategies.end())
      strategies.push_back(r.strategy);
  }
  std::set<int> sizes;
  for (const auto& r : runs) sizes.insert(r.size);
  std::vector<TeamPoint> points;
  for (const int size : sizes) {
    for (const auto& strategy : strategies) {
      for (const bool fto : {false, true}) {
        TeamPoint p;
        p.size = size;
        p.strategy = strategy;
        p.fto = fto;
        Mean lap, lap_length, worst, mean_idle, agmon_measured, agmon_model, agmon_p;
        std::vector<Mean> random, full;
        for (const auto& r : runs) {
          if (r.size != size || r.strategy != strategy || r.fto != fto) continue;
          ++p.runs;
          if (r.team.value("status", "") == "completed") ++p.completed;
          if (r.team.contains("agmon")) agmon_p.add(number_at(r.team.at("agmon"), "p"));
          p.collisions += r.team.value("collisions", 0);
          if (!r.team.contains("metrics")) continue;
          const auto& m = r.team.at("metrics");
          lap.add(number_at(m, "lap_mean_s"));
          lap_length.add(number_at(m, "lap_length_m"));
          worst.add(number_at(m, "idleness_worst_s"));
          mean_idle.add(number_at(m, "idleness_mean_s"));
          if (m.contains("intruders")) {
            const auto& rows = m.at("intruders");
            if (p.intruder_s.empty()) {
              for (const auto& row : rows) p.intruder_s.push_back(row.at("intruder_s").get<double>());
              random.resize(p.intruder_s.size());
              full.resize(p.intruder_s.size());
            }
            for (std::size_t k = 0; k < rows.size() && k < random.size(); ++k) {
              random[k].add(number_at(rows[k], "ppd_random"));
              full[k].add(number_at(rows[k], "ppd_full_knowledge"));
            }
          }
          if (m.contains("agmon") && m.at("agmon").is_object()) {
            agmon_measured.add(number_at(m.at("agmon"), "weakest_measured"));
            agmon_model.add(number_at(m.at("agmon"), "min_model"));
          }
        }
        if (p.runs == 0) continue;
        p.lap_mean_s = lap.value();
        p.lap_length_m = lap_length.value();
        p.idleness_worst_s = worst.value();
        p.idleness_mean_s = mean_idle.value();
        for (std::size_t k = 0; k < random.size(); ++k) {
          p.ppd_random.push_back(random[k].value());
          p.ppd_full.push_back(full[k].value());
        }
        p.agmon_weakest_measured = agmon_measured.value();
        p.agmon_min_model = agmon_model.value();
        p.agmon_p = agmon_p.value();
        points.push_back(std::move(p));
      }
    }
  }
  for (auto& p : points) {
    const auto reference = std::find_if(points.begin(), points.end(), [&](const TeamPoint& q) {
      return q.size == p.size && q.strategy == "cyclic" && !q.fto;
    });
    if (reference == points.end() || !reference->lap_mean_s || !p.lap_mean_s || !(*reference->lap_mean_s > 0.0))
      continue;
    // Per metre of lap where both runs say how long a lap is (runs before lap_length_m was
    // written: per lap).
    const double per_lap = *p.lap_mean_s / *reference->lap_mean_s;
    const bool lengths = p.lap_length_m && reference->lap_length_m && *p.lap_length_m > 0.0;
    p.cost_pct = 100.0 * ((lengths ? per_lap * *reference->lap_length_m / *p.lap_length_m : per_lap) - 1.0);
  }
  return points;
}

std::optional<double> detection(const TeamPoint& point, TeamAdversary adversary, std::size_t k) {
  const auto& values = adversary == TeamAdversary::random_intruder ? point.ppd_random : point.ppd_full;
  return k < values.size() ? values[k] : std::nullopt;
}

std::optional<TeamPoint> best_within(const std::vector<TeamPoint>& points, int size, TeamAdversary adversary,
                                     std::size_t k, double budget_pct) {
  std::optional<TeamPoint> best;
  for (const auto& p : points) {
    const auto d = detection(p, adversary, k);
    if (p.size != size || !d || !p.cost_pct || *p.cost_pct > budget_pct || p.completed < p.runs) continue;
    const auto best_d = best ? detection(*best, adversary, k) : std::nullopt;
    if (!best || *d > *best_d || (*d == *best_d && *p.cost_pct < *best->cost_pct)) best = p;
  }
  return best;
}

std::string team_csv(const std::vector<TeamPoint>& points) {
  std::ostringstream csv;
  csv << "size,strategy,fto,runs,completed,collisions,lap_mean_s,cost_pct,idleness_mean_s,idleness_worst_s,"
         "intruder_s,ppd_random,ppd_full_knowledge,agmon_weakest_measured,agmon_min_model\n";
  for (const auto& p : points) {
    for (std::size_t k = 0; k < std::max<std::size_t>(1, p.intruder_s.size()); ++k) {
      const bool has = k < p.intruder_s.size();
      csv << p.size << "," << p.strategy << "," << (p.fto ? "true" : "false") << "," << p.runs << "," << p.completed
          << "," << p.collisions << "," << fixed(p.lap_mean_s, 3) << "," << fixed(p.cost_pct, 2) << ","
          << fixed(p.idleness_mean_s, 3) << "," << fixed(p.idleness_worst_s, 3) << ","
          << (has ? fixed(p.intruder_s[k], 1) : "") << "," << (has ? fixed(p.ppd_random[k], 4) : "") << ","
          << (has ? fixed(p.ppd_full[k], 4) : "") << "," << fixed(p.agmon_weakest_measured, 4) << ","
          << fixed(p.agmon_min_model, 4) << "\n";
    }
  }
  return csv.str();
}

std::string team_markdown(const std::vector<TeamPoint>& points, const std::string& heading) {
  std::ostringstream md;
  md << heading << "\n\n";
  std::vector<double> intruders;
  for (const auto& p : points) {
    if (!p.intruder_s.empty()) {
      intruders = p.intruder_s;
      break;
    }
  }
  std::set<int> sizes;
  for (const auto& p : points) sizes.insert(p.size);
  // The finding: for each size and intruder, the FTO method's best against Agmon's team.
  md << "## Does the FTO method reach the detection of Agmon's optimum?\n\n"
     << "For each team size N and intruder time T: the best FTO team (`cyclic`, `spacing` or `partition` with the "
        "paper's FTOs on every robot) against the `agmon` team at p* without FTOs (p* for the first T; p = 1 where the "
        "model's optimum is degenerate, no p detecting at every segment), by the mean PPD over the runs, and each "
        "one's lap-time cost against the cyclic team of N without FTOs (per metre of lap: a partition robot's lap is "
        "its stretch there and back). An agmon team's laps are long: a lap ends on the first waypoint with every "
        "other visited since, and turning back delays that.\n\n"
     << "| N | T (s) | intruder | best FTO team | its PPD | its cost (%) | agmon | its PPD | its cost (%) | "
        "reached? |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const int size : sizes) {
    for (std::size_t k = 0; k < intruders.size(); ++k) {
      for (const TeamAdversary a : {TeamAdversary::random_intruder, TeamAdversary::full_knowledge_intruder}) {
        std::optional<TeamPoint> fto, agmon;
        for (const auto& p : points) {
          if (p.size != size) continue;
          const auto d = detection(p, a, k);
          if (!d) continue;
          if (p.fto && p.strategy != "agmon" && (!fto || *d > *detection(*fto, a, k))) fto = p;
          if (!p.fto && p.strategy == "agmon") agmon = p;
        }
        if (!fto || !agmon) continue;
        const double fd = *detection(*fto, a, k), ad = *detection(*agmon, a, k);
        md << "| " << size << " | " << fixed(intruders[k], 0) << " | " << adversary_label(a) << " | " << fto->label()
           << " | " << fixed(fd, 3) << " | " << fixed(fto->cost_pct, 1) << " | "
           << (agmon->agmon_p ? "agmon, p = " + fixed(agmon->agmon_p, 3) : agmon->label()) << " | " << fixed(ad, 3)
           << " | " << fixed(agmon->cost_pct, 1) << " | "
           << (fd >= ad ? "yes" : (fd >= ad - 0.05 ? "within 0.05" : "no")) << " |\n";
      }
    }
  }
  md << "\n## Best within a lap-time budget\n\nFor each N, T and intruder, the point with the highest mean PPD among "
        "those whose every run completed, within 10 % and within 25 % of the cyclic FTO-free team's lap time.\n\n"
     << "| N | T (s) | intruder | best within 10 % | PPD | best within 25 % | PPD |\n|---|---|---|---|---|---|---|\n";
  for (const int size : sizes) {
    for (std::size_t k = 0; k < intruders.size(); ++k) {
      for (const TeamAdversary a : {TeamAdversary::random_intruder, TeamAdversary::full_knowledge_intruder}) {
        const auto b10 = best_within(points, size, a, k, 10.0);
        const auto b25 = best_within(points, size, a, k, 25.0);
        md << "| " << size << " | " << fixed(intruders[k], 0) << " | " << adversary_label(a) << " | "
           << (b10 ? b10->label() : "none") << " | " << (b10 ? fixed(detection(*b10, a, k), 3) : "") << " | "
           << (b25 ? b25->label() : "none") << " | " << (b25 ? fixed(detection(*b25, a, k), 3) : "") << " |\n";
      }
    }
  }
  md << "\n## Every point\n\nMeans over the runs. PPD: the lowest of any 0.5 m section; idleness: the worst of any "
        "section (docs/metrics.md).\n\n| N | strategy | runs | completed | collisions | lap (s) | cost (%) | worst "
        "idleness (s)";
  for (const double t : intruders) md << " | PPD random, T " << fixed(t, 0) << " | PPD full, T " << fixed(t, 0);
  md << " | agmon weakest measured | model |\n|---|---|---|---|---|---|---|---";
  for (std::size_t k = 0; k < intruders.size(); ++k) md << "|---|---";
  md << "|---|---|\n";
  for (const auto& p : points) {
    md << "| " << p.size << " | " << p.label() << " | " << p.runs << " | " << p.completed << " | " << p.collisions
       << " | " << fixed(p.lap_mean_s, 1) << " | " << fixed(p.cost_pct, 1) << " | " << fixed(p.idleness_worst_s, 1);
    for (std::size_t k = 0; k < intruders.size(); ++k) {
      md << " | " << (k < p.ppd_random.size() ? fixed(p.ppd_random[k], 3) : "") << " | "
         << (k < p.ppd_full.size() ? fixed(p.ppd_full[k], 3) : "");
    }
    md << " | " << fixed(p.agmon_weakest_measured, 3) << " | " << fixed(p.agmon_min_model, 3) << " |\n";
  }
  return md.str();
}

}  // namespace protean::tools
