// A plugin as a user would write one: a shared library with an avoider registered by
// one macro. It drives a slow circle whatever it senses.
#include "controllers/plugins/plugin_registry.hpp"

namespace {

class CircleAvoider final : public protean::controllers::Avoider {
 public:
  explicit CircleAvoider(const protean::controllers::PluginContext& context)
      : speed_mps_(context.controller.params.count("speed_mps") ? context.controller.params.at("speed_mps") : 0.1) {}
  protean::controllers::DriveCommand step(const protean::controllers::Pose2&, const protean::controllers::RangeScan&,
                                          const Eigen::Vector2d&, double) override {
    return {speed_mps_, 0.5};
  }
  std::string_view mode() const override { return "circle"; }

 private:
  double speed_mps_;
};

}  // namespace

PROTEAN_REGISTER_AVOIDER(CircleAvoider, "test_circle", "drives a circle (a test plugin)");
PROTEAN_PLUGIN_LIBRARY()
