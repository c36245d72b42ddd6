#pragma once
// Agmon's abstract model of multi-robot perimeter patrol (Agmon, Kraus & Kaminka,
// "Multi-robot perimeter patrol in adversarial settings", ICRA 2008; "Multi-robot
// adversarial patrolling: facing a full-knowledge opponent", JAIR 42, 2011), in the
// convention of docs/controllers.md ("The abstract Agmon model"):
// * discrete time; the perimeter cut into segments; k robots d segments apart, moving
//   together (one random draw decides for all of them, so the spacing stays d);
// * at each step a robot that is not turning moves one segment on with probability p,
//   or starts a turn with probability 1 - p; a turn holds the robot in place for tau
//   steps, this one included, after which it faces the other way;
// * at time 0 robot A stands on segment 0 and robot B on segment d, both facing +;
// * an intruder at segment i in 1..d needs t steps; it is detected if A (at its
//   displacement x) or B (at d + x) stands on segment i at any time 1..t.
// PPD_i is the probability of that detection. The optimal p maximises min_i PPD_i.
// Plain math: no robot, no world; the physical team is measured against it.

#include <vector>

namespace protean::controllers::team {

/// The model's sizes, in segments and steps.
struct AgmonPatrol {
  int d_segments = 0;  ///< distance between consecutive robots (segments), >= 1
  int t_steps = 0;     ///< time the intruder needs to penetrate (steps), >= 1
  int tau_steps = 1;   ///< time a turn takes (steps), >= 1
};

/// Throws std::invalid_argument, naming the field, for sizes out of their range
/// (d in 1..100000, t in 1..500, tau in 1..500).
void validate(const AgmonPatrol& model);

/// PPD_i for i = 1..d (element i - 1), for the probability p in [0, 1] of going on.
/// Exact: a dynamic programme over (displacement, direction, turn steps left) with the
/// segment's two detecting positions absorbing.
std::vector<double> penetration_detection(const AgmonPatrol& model, double p);

/// The lowest of PPD_1..PPD_d for p.
double min_penetration_detection(const AgmonPatrol& model, double p);

/// The p that maximises min_i PPD_i, and that minimum.
struct AgmonOptimum {
  double p = 1.0;
  double min_ppd = 0.0;
};

/// The optimum: min_i PPD_i on p = 0, 0.01, ..., 1 (the smallest p of the grid's best
/// value), then a golden-section search on the grid step either side of it to 1e-7.
AgmonOptimum optimal_p(const AgmonPatrol& model);

}  // namespace protean::controllers::team
