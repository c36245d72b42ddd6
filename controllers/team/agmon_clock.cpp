#include "controllers/team/agmon_clock.hpp"

#include <algorithm>
#include <stdexcept>

namespace protean::controllers::team {

AgmonClock::AgmonClock(const AgmonSettings& settings) : settings_(settings), rng_(settings.seed ^ 0x61676d6f6eULL) {
  if (!(settings.p >= 0.0 && settings.p <= 1.0)) throw std::invalid_argument("agmon p: expected a number in [0, 1]");
  if (!(settings.step_s > 0.0)) throw std::invalid_argument("agmon step_s: expected a positive number");
  if (settings.turn_steps < 1) throw std::invalid_argument("agmon turn_steps: expected at least 1");
}

AgmonClock::Orders AgmonClock::at(double t_s) {
  Orders orders;
  // A tick may come a little after the decision was due (the ticks' rate need not divide
  // the step): the decision is taken at the first tick at or after it, and the next one
  // is due a step (or a hold) after the due time, so that the decisions do not drift.
  // A small tolerance keeps a due time reached in floating point from slipping a tick.
  constexpr double kDueTolerance_s = 1e-9;
  const auto due_s = [this] { return static_cast<double>(next_step_) * settings_.step_s; };
  if (t_s + kDueTolerance_s >= due_s()) {
    if (!decisions_.empty() && !decisions_.back().turn) displacement_ += decisions_.back().direction;
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    const bool turn = !(u < settings_.p);
    if (turn) direction_ = -direction_;
    decisions_.push_back({due_s(), turn, direction_});
    next_step_ += turn ? settings_.turn_steps : 1;
    orders.turn_back = turn;
  }
  orders.holding = !decisions_.empty() && decisions_.back().turn && t_s + kDueTolerance_s < due_s();
  return orders;
}

double AgmonClock::displacement_steps(double t_s) const {
  if (decisions_.empty()) return 0.0;
  const AgmonDecision& last = decisions_.back();
  if (last.turn) return static_cast<double>(displacement_);
  const double share = std::clamp((t_s - last.t_s) / settings_.step_s, 0.0, 1.0);
  return static_cast<double>(displacement_) + last.direction * share;
}

}  // namespace protean::controllers::team
