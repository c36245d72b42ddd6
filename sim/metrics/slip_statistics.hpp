#pragma once
// Wheel slip over a whole run in constant memory: every physics step's |slip ratio| of
// each wheel on the ground goes into a fine histogram (0.001 wide bins up to 2, beyond
// that one bin), from which the mean is exact and quantiles good to a bin.

#include <array>
#include <cstdint>
#include <optional>

namespace protean::sim::metrics {

class SlipStatistics {
 public:
  void add(double abs_slip_ratio, double threshold);

  std::int64_t samples() const { return samples_; }
  std::optional<double> mean() const;
  /// The q-quantile (0..1), to the bin's upper edge.
  std::optional<double> quantile(double q) const;
  /// Share of the samples above the threshold given to add().
  std::optional<double> fraction_above() const;

 private:
  static constexpr int kBins = 2000;
  static constexpr double kBinWidth = 0.001;
  std::array<std::int64_t, kBins + 1> bins_{};  ///< the last holds everything from 2 up
  std::int64_t samples_ = 0;
  std::int64_t above_ = 0;
  double sum_ = 0.0;
};

}  // namespace protean::sim::metrics
