// A sensor-filter plugin as a user would write one: it blinds the rays within
// `controller.params.blind_half_angle_deg` (default 45) of straight ahead, as a sensor
// with a dead sector would read (nothing hit there).
#include <cmath>
#include <numbers>

#include "controllers/core/angles.hpp"
#include "controllers/plugins/plugin_registry.hpp"

namespace {

class BlindSector final : public protean::controllers::SensorFilter {
 public:
  explicit BlindSector(const protean::controllers::PluginContext& context)
      : half_angle_rad_(protean::controllers::deg_to_rad(context.controller.params.count("blind_half_angle_deg")
                                                             ? context.controller.params.at("blind_half_angle_deg")
                                                             : 45.0)) {}
  void apply(const protean::controllers::FilterContext&, protean::controllers::RangeScan& scan) override {
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
      if (std::abs(scan.angle_rad[i]) <= half_angle_rad_) scan.range_m[i] = scan.max_range_m;
    }
  }

 private:
  double half_angle_rad_;
};

}  // namespace

PROTEAN_REGISTER_FILTER(BlindSector, "test_blind_sector", "blinds the rays near straight ahead (a test plugin)");
PROTEAN_PLUGIN_LIBRARY()
