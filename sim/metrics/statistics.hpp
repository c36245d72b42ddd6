#pragma once
// Small descriptive statistics over samples.

#include <optional>
#include <vector>

namespace protean::sim::metrics {

/// The q-quantile (0..1) by linear interpolation between order statistics.
std::optional<double> quantile(std::vector<double> values, double q);
std::optional<double> mean(const std::vector<double>& values);
/// The middle value, or the mean of the two middle ones.
std::optional<double> median(std::vector<double> values);
/// The sample standard deviation (n - 1); empty below two values.
std::optional<double> sample_standard_deviation(const std::vector<double>& values);
/// Root of the mean square of `values - reference` (the paper's eq. 7/8 RMSD).
std::optional<double> rms_deviation(const std::vector<double>& values, double reference);

}  // namespace protean::sim::metrics
