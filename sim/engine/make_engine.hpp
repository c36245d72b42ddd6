#pragma once
// The engine a scenario asks for (physics.engine).

#include <memory>

#include "sim/engine/engine.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// Builds the scenario's engine; throws ScenarioError for a bad robot or mesh file.
std::unique_ptr<Engine> make_engine(const Scenario& scenario);

}  // namespace protean::sim
