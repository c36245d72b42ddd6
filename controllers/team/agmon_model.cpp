#include "controllers/team/agmon_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace protean::controllers::team {

namespace {

void require_in(const char* name, int value, int low, int high) {
  if (value < low || value > high) {
    throw std::invalid_argument(std::string(name) + " must be in " + std::to_string(low) + ".." + std::to_string(high) +
                                ", got " + std::to_string(value));
  }
}

/// PPD of one segment: the probability that the robots' common displacement x stands on
/// `a_hi` (robot A on the segment) or `a_lo` (robot B on it) at some time 1..t.
double segment_detection(const AgmonPatrol& m, double p, int a_hi, int a_lo) {
  const int t = m.t_steps, tau = m.tau_steps;
  // |x| <= s <= t, and the walk moves one segment at most per step, so it never passes
  // an absorbing position: [a_lo, a_hi] within [-t, t] holds every position it can take.
  const int lo = std::max(a_lo, -t), hi = std::min(a_hi, t);
  if (lo > hi) return 0.0;
  const int positions = hi - lo + 1;
  const auto index = [&](int x, int dir, int rem) {
    return (static_cast<std::size_t>(x - lo) * 2 + static_cast<std::size_t>(dir > 0 ? 1 : 0)) *
               static_cast<std::size_t>(tau) +
           static_cast<std::size_t>(rem);
  };
  std::vector<double> mass(static_cast<std::size_t>(positions) * 2 * static_cast<std::size_t>(tau), 0.0);
  std::vector<double> next(mass.size(), 0.0);
  mass[index(0, +1, 0)] = 1.0;  // time 0: x = 0, facing +, not turning (not yet counted)
  double detected = 0.0;
  for (int s = 1; s <= t; ++s) {
    std::fill(next.begin(), next.end(), 0.0);
    for (int x = lo; x <= hi; ++x) {
      for (const int dir : {-1, +1}) {
        for (int rem = 0; rem < tau; ++rem) {
          const double w = mass[index(x, dir, rem)];
          if (w == 0.0) continue;
          if (rem > 0) {
            next[index(x, dir, rem - 1)] += w;  // still turning: in place
          } else {
            // Go on one segment, or start a turn (facing the other way once it ends,
            // which is where it next moves; in place for tau steps, this one included).
            if (x + dir >= lo && x + dir <= hi) next[index(x + dir, dir, 0)] += p * w;
            next[index(x, -dir, tau - 1)] += (1.0 - p) * w;
          }
        }
      }
    }
    mass.swap(next);
    for (const int x : {a_hi, a_lo}) {
      if (x < lo || x > hi) continue;
      for (const int dir : {-1, +1}) {
        for (int rem = 0; rem < tau; ++rem) {
          detected += mass[index(x, dir, rem)];
          mass[index(x, dir, rem)] = 0.0;
        }
      }
    }
  }
  return detected;
}

}  // namespace

void validate(const AgmonPatrol& model) {
  require_in("d (segments between robots)", model.d_segments, 1, 100000);
  require_in("t (the intruder's steps)", model.t_steps, 1, 500);
  require_in("tau (a turn's steps)", model.tau_steps, 1, 500);
}

std::vector<double> penetration_detection(const AgmonPatrol& model, double p) {
  validate(model);
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("p must be in [0, 1], got " + std::to_string(p));
  std::vector<double> ppd(static_cast<std::size_t>(model.d_segments), 0.0);
  for (int i = 1; i <= model.d_segments; ++i) ppd[i - 1] = segment_detection(model, p, i, i - model.d_segments);
  return ppd;
}

double min_penetration_detection(const AgmonPatrol& model, double p) {
  const auto ppd = penetration_detection(model, p);
  return *std::min_element(ppd.begin(), ppd.end());
}

AgmonOptimum optimal_p(const AgmonPatrol& model) {
  validate(model);
  constexpr int kGrid = 100;
  AgmonOptimum best{0.0, -1.0};
  for (int g = 0; g <= kGrid; ++g) {
    const double p = static_cast<double>(g) / kGrid;
    const double value = min_penetration_detection(model, p);
    if (value > best.min_ppd) best = {p, value};
  }
  // Golden section on the grid step either side of the grid's best.
  const double step = 1.0 / kGrid;
  double a = std::max(0.0, best.p - step), b = std::min(1.0, best.p + step);
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - ratio * (b - a), e = a + ratio * (b - a);
  double fc = min_penetration_detection(model, c), fe = min_penetration_detection(model, e);
  while (b - a > 1e-7) {
    if (fc >= fe) {
      b = e;
      e = c;
      fe = fc;
      c = b - ratio * (b - a);
      fc = min_penetration_detection(model, c);
    } else {
      a = c;
      c = e;
      fc = fe;
      e = a + ratio * (b - a);
      fe = min_penetration_detection(model, e);
    }
  }
  const double p = (a + b) / 2.0;
  const double value = min_penetration_detection(model, p);
  if (value > best.min_ppd) best = {p, value};
  return best;
}

}  // namespace protean::controllers::team
