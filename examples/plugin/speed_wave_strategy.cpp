// A strategy: the avoider's speed follows a slow wave between 60 % and 100 %, a period
// of `controller.params.wave_period_s` (default 20 s). Nothing else changes.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/plugins/plugin_registry.hpp"

namespace {

using namespace protean::controllers;

class SpeedWave final : public Strategy {
 public:
  explicit SpeedWave(const PluginContext& c)
      : period_s_(c.controller.params.count("wave_period_s") ? c.controller.params.at("wave_period_s") : 20.0) {}
  DriveCommand shape(const FilterContext& context, const DriveCommand& command) override {
    const double phase = 2.0 * std::numbers::pi * context.t_s / std::max(period_s_, 1e-3);
    return {command.v_mps * (0.8 + 0.2 * std::sin(phase)), command.omega_radps};
  }

 private:
  double period_s_;
};

}  // namespace

PROTEAN_REGISTER_STRATEGY(SpeedWave, "example_speed_wave", "speed along a slow wave (example plugin)");
