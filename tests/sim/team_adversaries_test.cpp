// A team's adversaries: each figure is its weakest robot's (sim/run/team_adversaries.hpp).
#include "sim/run/team_adversaries.hpp"

#include <vector>

#include <catch2/catch.hpp>

using namespace protean;

TEST_CASE("a team's adversary figures are the weakest robot's, highest hit or lowest error, a tie to the first",
          "[team]") {
  std::vector<nlohmann::ordered_json> robots(3);
  robots[0] = {{"firing_fraction_cv", 0.5},
               {"ambush_hit_weakest_out_of_sample", 0.2},
               {"aware_next_error_median_s_k1", 3.0},
               {"aware_recall", nullptr}};
  robots[1] = {{"firing_fraction_cv", 0.7},
               {"ambush_hit_weakest_out_of_sample", 0.1},
               {"aware_next_error_median_s_k1", 2.0},
               {"aware_recall", nullptr}};
  robots[2] = {
      {"firing_fraction_cv", 0.7}, {"ambush_hit_weakest_out_of_sample", 0.2}, {"aware_next_error_median_s_k1", 2.5}};
  const auto team = sim::team_adversaries(robots);
  const auto figure = [&](const std::string& key) -> nlohmann::ordered_json {
    for (const auto& entry : team) {
      if (entry["figure"] == key) return entry;
    }
    return nullptr;
  };
  // The CV sniper fires most often at robots 1 and 2 (0.7): the first of them.
  CHECK(figure("firing_fraction_cv")["value"] == 0.7);
  CHECK(figure("firing_fraction_cv")["robot"] == 1);
  // The ambusher hits robots 0 and 2 at 0.2: robot 0.
  CHECK(figure("ambush_hit_weakest_out_of_sample")["robot"] == 0);
  // The method-aware adversary foretells robot 1's next FTO best (2.0 s off).
  CHECK(figure("aware_next_error_median_s_k1")["value"] == 2.0);
  CHECK(figure("aware_next_error_median_s_k1")["robot"] == 1);
  // No robot has a recall (FTO-free), nor a figure the robots never had: left out.
  CHECK(figure("aware_recall").is_null());
  CHECK(figure("firing_fraction_imm").is_null());
  CHECK(team.size() == 3);
  CHECK(sim::team_adversaries({}).empty());
}
