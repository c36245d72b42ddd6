#pragma once
// The `agmon` team strategy's one shared decision (Agmon, Kraus & Kaminka, ICRA 2008;
// JAIR 42, 2011), on the physical team's clock (docs/controllers.md, "Teams"): the
// abstract model's step (agmon_model.hpp) made a stretch of time step_s, the time a robot
// at cruise speed takes over one segment.
//
//   decisions at t_0 = 0 and then at t_{k+1} = t_k + step_s after "go on", or
//   t_k + turn_steps * step_s after "turn" (the turn holds every robot in place for
//   turn_steps steps, this one included, as in the model); at each, one uniform draw u
//   on [0, 1) from the team's stream: u < p goes on, else every robot turns back.
//
// What each robot knows: the team's decision, broadcast the moment it is drawn (no delay,
// no loss). One draw for all keeps the spacing, as in the model.

#include <cstdint>
#include <random>
#include <vector>

namespace protean::controllers::team {

struct AgmonSettings {
  double p = 1.0;          ///< probability of going on at a decision, in [0, 1]
  double step_s = 1.0;     ///< the model's step: one segment at cruise speed (s), > 0
  int turn_steps = 1;      ///< tau: a turn's hold, in steps (>= 1)
  std::uint64_t seed = 0;  ///< the team's stream
};

/// One decision as drawn.
struct AgmonDecision {
  double t_s = 0.0;  ///< when it was due (a multiple of step_s from the start)
  bool turn = false;
  int direction = 1;  ///< the team's direction of travel after it (+1 the waypoints' order)
};

class AgmonClock {
 public:
  /// Throws std::invalid_argument for p outside [0, 1], step_s <= 0 or turn_steps < 1.
  explicit AgmonClock(const AgmonSettings& settings);

  /// What the team does at tick time `t_s` (non-decreasing from call to call).
  struct Orders {
    bool turn_back = false;  ///< a turn was decided at this tick: every robot turns round
    bool holding = false;    ///< the team is within a turn's hold (from its decision on)
  };
  Orders at(double t_s);

  /// The team's displacement along the loop at `t_s` (after at(t_s)), in segments from the
  /// start: each "go on" moves it one segment in the direction of travel at an even pace
  /// over its step, a turn holds it. The place each robot is kept near (grid_pace.hpp).
  double displacement_steps(double t_s) const;

  /// Every decision drawn so far, in order.
  const std::vector<AgmonDecision>& decisions() const { return decisions_; }

 private:
  AgmonSettings settings_;
  std::mt19937_64 rng_;
  std::int64_t next_step_ = 0;  ///< when the next decision is due, in steps from the start
  int direction_ = 1;
  std::int64_t displacement_ = 0;  ///< segments moved up to the last decision's step
  std::vector<AgmonDecision> decisions_;
};

}  // namespace protean::controllers::team
