#include "sim/run/team_adversaries.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace protean::sim {

namespace {

/// A figure the adversary wants high (a hit, a firing) or low (an error).
enum class Better { higher, lower };

struct Figure {
  std::string_view key;
  Better better;
};

// The snipers (summary.json's firing fractions), the ambusher's weakest section in and
// out of sample, and the method-aware adversary's recall and next-FTO error.
constexpr Figure kFigures[] = {
    {"firing_fraction_cv", Better::higher},
    {"firing_fraction_ctr", Better::higher},
    {"firing_fraction_kalman_cv", Better::higher},
    {"firing_fraction_kalman_cv_tuned", Better::higher},
    {"firing_fraction_kalman_ca", Better::higher},
    {"firing_fraction_kalman_ca_tuned", Better::higher},
    {"firing_fraction_ekf_ct", Better::higher},
    {"firing_fraction_ekf_ct_tuned", Better::higher},
    {"firing_fraction_imm", Better::higher},
    {"firing_fraction_imm_tuned", Better::higher},
    {"ambush_hit_weakest_in_sample", Better::higher},
    {"ambush_hit_weakest_out_of_sample", Better::higher},
    {"aware_recall", Better::higher},
    {"aware_next_error_median_s_k1", Better::lower},
};

}  // namespace

nlohmann::ordered_json team_adversaries(std::span<const nlohmann::ordered_json> robot_metrics) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Figure& figure : kFigures) {
    const std::string key(figure.key);
    std::optional<double> best;
    std::size_t robot = 0;
    for (std::size_t k = 0; k < robot_metrics.size(); ++k) {
      const auto it = robot_metrics[k].find(key);
      if (it == robot_metrics[k].end() || !it->is_number()) continue;
      const double value = it->get<double>();
      // The first robot wins a tie: the same team gives the same index.
      if (!best || (figure.better == Better::higher ? value > *best : value < *best)) {
        best = value;
        robot = k;
      }
    }
    if (best) out.push_back({{"figure", key}, {"value", *best}, {"robot", robot}});
  }
  return out;
}

nlohmann::ordered_json team_ambush_json(const metrics::TeamAmbushReport& report) {
  auto score = [](const std::optional<metrics::TeamAmbushReport::Score>& s) {
    if (!s) return nlohmann::ordered_json(nullptr);
    return nlohmann::ordered_json{{"weakest_round_hit", s->weakest_round_hit},
                                  {"weakest_passage_hit", s->weakest_passage_hit},
                                  {"median_round_hit", s->median_round_hit},
                                  {"weakest_m", {s->weakest_m.x(), s->weakest_m.y()}}};
  };
  return {{"sections", report.sections},
          {"in_sample", score(report.in_sample)},
          {"out_of_sample", score(report.out_of_sample)}};
}

}  // namespace protean::sim
