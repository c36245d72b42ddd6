#pragma once
// Mean time between FTOs: the paper's eq. 6, the true expectation for uniform t_s and
// t_a, and what a run measured.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace protean::sim::metrics {

/// The paper's eq. 6: ((t_s,max - t_s,min) + (t_a,max - t_a,min)) / 2.
double mtbfto_eq6_s(const Eigen::Vector2d& t_s_range_s, const Eigen::Vector2d& t_a_range_s);

/// E[t_s + t_a] for uniform t_s and t_a: (t_s,min + t_s,max) / 2 + (t_a,min + t_a,max) / 2,
/// the true mean interval between successive appearances.
double mtbfto_expected_s(const Eigen::Vector2d& t_s_range_s, const Eigen::Vector2d& t_a_range_s);

/// Mean interval between successive appearance times (empty with fewer than two).
std::optional<double> mean_interval_s(const std::vector<double>& appearance_times_s);

}  // namespace protean::sim::metrics
