#include "controllers/fto/fto_schedule.hpp"

namespace protean::controllers {

FtoSchedule::FtoSchedule(std::unique_ptr<FtoSource> source) : source_(std::move(source)) { pending_ = draw(1, 0.0); }

ScheduledFto FtoSchedule::draw(std::int64_t index, double previous_end_s) {
  ScheduledFto fto;
  fto.index = index;
  fto.times = source_->next();
  fto.tau_s = previous_end_s + fto.times.t_s;
  return fto;
}

FtoSchedule::Change FtoSchedule::update(double t_s) {
  Change change;
  if (active_ && t_s >= active_->end_s()) {
    change.vanished = active_;
    // The next FTO is generated when the previous one becomes inactive.
    pending_ = draw(active_->index + 1, active_->end_s());
    active_.reset();
  }
  if (!active_ && t_s >= pending_.tau_s) {
    active_ = pending_;
    change.appeared = active_;
  }
  return change;
}

}  // namespace protean::controllers
