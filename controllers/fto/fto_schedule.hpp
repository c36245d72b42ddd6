#pragma once
// When FTOs are active, as in the paper: F_j becomes active t_s,j after F_(j-1) became
// inactive and stays active t_a,j; at most one at a time. So its absolute appearance
// time is eq. 2: tau_s,j = t_s,j + sum_{k<j} (t_s,k + t_a,k).

#include <cstdint>
#include <memory>
#include <optional>

#include "controllers/fto/fto_source.hpp"

namespace protean::controllers {

struct ScheduledFto {
  std::int64_t index = 0;  ///< 1-based
  FtoTimes times;
  double tau_s = 0.0;  ///< absolute appearance time, eq. 2 (s)
  double end_s() const { return tau_s + times.t_a; }
};

class FtoSchedule {
 public:
  explicit FtoSchedule(std::unique_ptr<FtoSource> source);

  struct Change {
    std::optional<ScheduledFto> vanished;  ///< an FTO that ended at or before t
    std::optional<ScheduledFto> appeared;  ///< an FTO that began at or before t
  };
  /// Advances to time `t_s` (non-decreasing). At most one FTO vanishes and one appears
  /// per call; call at the control rate.
  Change update(double t_s);
  const std::optional<ScheduledFto>& active() const { return active_; }
  const ScheduledFto& pending() const { return pending_; }

 private:
  ScheduledFto draw(std::int64_t index, double previous_end_s);

  std::unique_ptr<FtoSource> source_;
  std::optional<ScheduledFto> active_;
  ScheduledFto pending_;
};

}  // namespace protean::controllers
