#pragma once
// The patrol's schedule as an adversary who watches the waypoints sees it: each
// waypoint's idleness (the time between consecutive visits of it) and the entropy of the
// order of visits. A visit is the moment the mission counts a waypoint as reached.
//
// Visit-order entropy: the conditional entropy of the next waypoint visited given the
// one just visited, in bits, from the sequence's transition counts:
//   H = - sum_i p(i) sum_j p(j | i) log2 p(j | i),
// p(i) the share of transitions leaving i and p(j | i) the share of those that go to j.
// A fixed cyclic order (the paper's square, with or without FTOs) has H = 0: the next
// waypoint is always known.

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace protean::sim::metrics {

class VisitSchedule {
 public:
  void visit(std::size_t waypoint, double t_s);

  struct Idleness {
    std::size_t waypoint = 0;
    std::int64_t intervals = 0;  ///< consecutive visit pairs
    double mean_s = 0.0;
    double worst_s = 0.0;
  };
  /// Per waypoint visited at least twice, in waypoint order.
  std::vector<Idleness> idleness() const;
  /// Empty before the first transition.
  std::optional<double> order_entropy_bits() const;

 private:
  std::map<std::size_t, std::vector<double>> visits_s_;
  std::map<std::pair<std::size_t, std::size_t>, std::int64_t> transitions_;
  std::optional<std::size_t> last_;
};

}  // namespace protean::sim::metrics
