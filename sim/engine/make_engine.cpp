#include "sim/engine/make_engine.hpp"

#include "sim/engine/bullet_engine.hpp"
#include "sim/engine/kinematic_engine.hpp"

namespace protean::sim {

std::unique_ptr<Engine> make_engine(const Scenario& scenario) {
  switch (scenario.physics.engine) {
    case EngineKind::kinematic:
      return std::make_unique<KinematicEngine>(scenario);
    case EngineKind::bullet:
      break;
  }
  return std::make_unique<BulletEngine>(scenario);
}

}  // namespace protean::sim
