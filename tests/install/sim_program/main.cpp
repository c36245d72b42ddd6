// One lap of a shipped world, run through the simulator's library: prints the status and
// the laps completed. usage: one_lap WORLD OUT_DIR
#include <cstdio>
#include <string>
#include <vector>

#include "sim/run/run_folder.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const std::vector<std::string> overrides{"mission.laps=1", "physics.engine=kinematic"};
  const auto scenario = protean::sim::scenario::load_scenario_file(argv[1], overrides);
  protean::sim::Simulation simulation(scenario);
  protean::sim::RunOptions options;
  options.out_dir = argv[2];
  protean::sim::prepare_run_folder(options.out_dir);
  const auto result = simulation.run(options);
  std::printf("%s %lld\n", std::string(protean::sim::to_string(result.status)).c_str(),
              static_cast<long long>(result.laps_completed));
  return 0;
}
