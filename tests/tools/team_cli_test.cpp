// protean team: the study's figures worked by hand, and a small study end to end.
#include <algorithm>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/run_process.hpp"
#include "tests/tools/cli_support.hpp"
#include "tools/protean/team_study.hpp"

using protean::test::run_protean;
using protean::test::TempDir;
using protean::test::cli::kWorlds;
using namespace protean::tools;
using Catch::Matchers::WithinAbs;
namespace fs = std::filesystem;

namespace {

TeamStudyRun made_run(int size, const std::string& strategy, bool fto, double lap_s, double ppd_random, double ppd_full,
                      const std::string& status = "completed") {
  TeamStudyRun run{size, strategy, fto, {}};
  run.team["status"] = status;
  run.team["collisions"] = 0;
  run.team["metrics"]["lap_mean_s"] = lap_s;
  run.team["metrics"]["idleness_worst_s"] = lap_s / size;
  run.team["metrics"]["intruders"] = nlohmann::ordered_json::array(
      {{{"intruder_s", 60.0}, {"ppd_random", ppd_random}, {"ppd_full_knowledge", ppd_full}}});
  return run;
}
}  // namespace

TEST_CASE("the team study's means, costs and budgets, worked by hand", "[cli][team]") {
  // Teams of 2. cyclic without FTOs: laps 100 and 110 s, mean 105 s (the reference);
  // PPD random (0.4 + 0.5) / 2 = 0.45, full 0. cyclic + FTOs: lap 113.4 s, +8 %, random
  // 0.55, full 0.1. spacing + FTOs: lap 126 s, +20 %, random 0.6, full 0.3. agmon without
  // FTOs: lap 157.5 s, +50 %, random 0.5, full 0.4; one of its runs failed (counted,
  // scored, but it is no budget's best).
  const std::vector<TeamStudyRun> runs{
      made_run(2, "cyclic", false, 100.0, 0.4, 0.0), made_run(2, "cyclic", false, 110.0, 0.5, 0.0),
      made_run(2, "cyclic", true, 113.4, 0.55, 0.1), made_run(2, "spacing", true, 126.0, 0.6, 0.3),
      made_run(2, "agmon", false, 157.5, 0.5, 0.4),  made_run(2, "agmon", false, 157.5, 0.5, 0.4, "stuck"),
  };
  const auto points = team_points(runs);
  REQUIRE(points.size() == 4);  // cyclic, cyclic + FTOs, spacing + FTOs, agmon (no run of the others)
  CHECK(points[0].label() == "cyclic");
  CHECK_THAT(*points[0].lap_mean_s, WithinAbs(105.0, 1e-12));
  CHECK_THAT(*points[0].cost_pct, WithinAbs(0.0, 1e-12));
  CHECK_THAT(*points[0].ppd_random[0], WithinAbs(0.45, 1e-12));
  CHECK(points[1].label() == "cyclic + FTOs");
  CHECK_THAT(*points[1].cost_pct, WithinAbs(8.0, 1e-9));
  CHECK(points[2].label() == "spacing + FTOs");
  CHECK_THAT(*points[2].cost_pct, WithinAbs(20.0, 1e-9));
  CHECK(points[3].label() == "agmon");
  CHECK(points[3].runs == 2);
  CHECK(points[3].completed == 1);
  CHECK_THAT(*points[3].cost_pct, WithinAbs(50.0, 1e-9));
  // Within 10 %: cyclic + FTOs has the most random-start detection (0.55); within 25 %,
  // spacing + FTOs (0.6). The full-knowledge intruder: 0.1 and 0.3. agmon's 0.4 is over
  // budget and has a failed run.
  CHECK(best_within(points, 2, TeamAdversary::random_intruder, 0, 10.0)->label() == "cyclic + FTOs");
  CHECK(best_within(points, 2, TeamAdversary::random_intruder, 0, 25.0)->label() == "spacing + FTOs");
  CHECK(best_within(points, 2, TeamAdversary::full_knowledge_intruder, 0, 10.0)->label() == "cyclic + FTOs");
  CHECK(best_within(points, 2, TeamAdversary::full_knowledge_intruder, 0, 100.0)->label() == "spacing + FTOs");
  CHECK_FALSE(best_within(points, 3, TeamAdversary::random_intruder, 0, 100.0));
  // The finding's row: the best FTO team (spacing, 0.3 full knowledge) against agmon (0.4): not reached.
  const std::string md = team_markdown(points, "# t");
  CHECK(md.find("| 2 | 60 | full-knowledge intruder | spacing + FTOs | 0.300 | 20.0 | agmon | 0.400 | 50.0 | no |") !=
        std::string::npos);
  CHECK(md.find("| 2 | 60 | random-start intruder | spacing + FTOs | 0.600 | 20.0 | agmon | 0.500 | 50.0 | yes |") !=
        std::string::npos);
}

TEST_CASE("the team study's lap-time cost is per metre of lap where the runs give a lap's length", "[cli][team]") {
  // Teams of 2 on a 40 m loop: cyclic FTO-free laps of 100 s over 40 m (2.5 s/m). A
  // partition team's laps are round trips of a 19.4 m stretch (2 x 9.7 m) in 52 s: 2.68 s/m,
  // a cost of 52 / 19.4 / 2.5 - 1 = +7.2 %, not the -48 % of its laps' times alone.
  std::vector<TeamStudyRun> runs{made_run(2, "cyclic", false, 100.0, 0.4, 0.0),
                                 made_run(2, "partition", false, 52.0, 0.3, 0.2)};
  runs[0].team["metrics"]["lap_length_m"] = 40.0;
  runs[1].team["metrics"]["lap_length_m"] = 19.4;
  const auto points = team_points(runs);
  REQUIRE(points.size() == 2);
  CHECK(points[1].label() == "partition");
  CHECK_THAT(*points[1].lap_length_m, WithinAbs(19.4, 1e-12));
  CHECK_THAT(*points[1].cost_pct, WithinAbs(100.0 * (52.0 / 19.4 / 2.5 - 1.0), 1e-9));
}

TEST_CASE("a small team study runs end to end, resumes, and reports every point", "[cli][team]") {
  TempDir dir;
  const std::string out = (fs::path(dir.path()) / "study").string();
  const std::string args = "team " + kWorlds + "/team_paper.yaml --sizes 1,2 --strategies cyclic,agmon --repeat 1 " +
                           "--laps 1 --intruder-s 60 --out " + out + " --quiet";
  REQUIRE(run_protean(args).exit_status == 0);
  const std::string csv = protean::test::read_text_file(out + "/team.csv");
  // 2 sizes x 2 strategies x FTOs off and on, one intruder: 8 rows and the header.
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 9);
  CHECK(csv.find("\n1,cyclic,false,1,1,0,") != std::string::npos);
  CHECK(csv.find("\n2,agmon,true,1,1,0,") != std::string::npos);
  CHECK(fs::exists(out + "/team.md"));
  CHECK(fs::exists(out + "/team.png"));
  // Run again: every run is found finished, and the report is the same.
  REQUIRE(run_protean(args).exit_status == 0);
  CHECK(protean::test::read_text_file(out + "/team.csv") == csv);
  CHECK(protean::test::read_text_file(out + "/team.md").find("8 team runs, kinematic engine") != std::string::npos);
  // A study's keys are refused from --set, and an engine that is not one.
  CHECK(run_protean("team " + kWorlds + "/team_paper.yaml --set team.size=3 --out " + out + "2").exit_status == 2);
  const auto engine = run_protean("team " + kWorlds + "/team_paper.yaml --engine ode --out " + out + "3");
  CHECK(engine.exit_status == 2);
  CHECK_THAT(engine.output, Catch::Contains("--engine: expected kinematic or bullet, found 'ode'"));
  CHECK_FALSE(fs::exists(out + "3"));
}

TEST_CASE("a Bullet team study: the runs are Bullet teams, and the report says so", "[cli][team]") {
  TempDir dir;
  const std::string out = (fs::path(dir.path()) / "study").string();
  REQUIRE(run_protean("team " + kWorlds + "/team_paper.yaml --engine bullet --sizes 2 --strategies cyclic --repeat 1 " +
                      "--laps 1 --intruder-s 60 --out " + out + " --quiet")
              .exit_status == 0);
  CHECK(protean::test::read_text_file(out + "/team.md").find("2 team runs, bullet engine") != std::string::npos);
  CHECK(protean::test::read_text_file(out + "/team.csv").find("\n2,cyclic,true,1,1,0,") != std::string::npos);
  // Each run's team ran on Bullet: its team.json says so (the study keeps only that file).
  int runs = 0;
  for (const auto& entry : fs::directory_iterator(out + "/runs")) {
    const auto team = nlohmann::json::parse(protean::test::read_text_file((entry.path() / "team.json").string()));
    CHECK(team["engine"] == "bullet");
    CHECK(team["collisions"] == 0);
    ++runs;
  }
  CHECK(runs == 2);  // FTOs off and on
}
