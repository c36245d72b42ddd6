// A plugin library whose registration throws after registering an avoider: protean
// refuses it, and the avoider it did register is not taken either.
#include <stdexcept>

#include "controllers/plugins/plugin_registry.hpp"

namespace {

class Standstill final : public protean::controllers::Avoider {
 public:
  explicit Standstill(const protean::controllers::PluginContext&) {}
  protean::controllers::DriveCommand step(const protean::controllers::Pose2&, const protean::controllers::RangeScan&,
                                          const Eigen::Vector2d&, double) override {
    return {};
  }
  std::string_view mode() const override { return "still"; }
};

}  // namespace

PROTEAN_REGISTER_AVOIDER(Standstill, "test_half_registered", "registered before the throw (a test plugin)");
static const bool protean_test_throws = protean::controllers::plugin_detail::defer(
    [](protean::controllers::PluginRegistry&) { throw std::runtime_error("the licence file is missing"); });
PROTEAN_PLUGIN_LIBRARY()
