// An FTO source: FTOs at a fixed rhythm, sides alternating, handed to protean's own FTO
// injector (placement, dodge fit, holds) and run as a strategy, so the run records its
// FTOs in ftos.csv and the adversaries see them. A deliberately predictable schedule, the
// opposite of the paper's cat map: compare the two with `protean strategies`.
#include <memory>

#include "controllers/plugins/plugin_registry.hpp"
#include "controllers/strategy/strategy.hpp"

namespace {

using namespace protean::controllers;

class MetronomeSource final : public FtoSource {
 public:
  MetronomeSource(double wait_s, double active_s) : wait_s_(wait_s), active_s_(active_s) {}
  FtoTimes next() override {
    side_ = opposite(side_);
    return {wait_s_, active_s_, side_};
  }

 private:
  double wait_s_, active_s_;
  DodgeSide side_ = DodgeSide::right;
};

/// protean's FTO injector, built as the "fto" strategy builds it (make_fto_injector), with
/// the metronome's times: the middle of the scenario's t_s and t_a ranges. (Under any
/// strategy but "fto" the scenario's fto section comes switched off; this one switches it
/// on.)
class MetronomeFtos final : public Strategy {
 public:
  explicit MetronomeFtos(const PluginContext& c) {
    FtoConfig fto = c.fto;
    fto.enabled = true;
    injector_ = make_fto_injector(c, fto,
                                  std::make_unique<MetronomeSource>(0.5 * (fto.t_s_range_s.x() + fto.t_s_range_s.y()),
                                                                    0.5 * (fto.t_a_range_s.x() + fto.t_a_range_s.y())));
  }
  void filter(const FilterContext& context, RangeScan& scan) override { injector_->apply(context, scan); }
  FtoFilter* ftos() override { return injector_.get(); }

 private:
  std::unique_ptr<FtoInjector> injector_;
};

}  // namespace

PROTEAN_REGISTER_STRATEGY(MetronomeFtos, "example_metronome", "FTOs at a fixed rhythm (example plugin's FTO source)");
