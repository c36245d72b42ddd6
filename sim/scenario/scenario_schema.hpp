#pragma once
// The scenario format: every key, its default, its allowed values and its meaning, and
// the rules that tie keys together (rates that divide the physics rate, min <= max...).

#include "sim/scenario/field_visitor.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim::scenario {

/// Largest simulated duration a scenario may ask for (30 days, in s).
inline constexpr double kMaxDurationS = 30.0 * 24.0 * 3600.0;
/// Largest ray count of the range sensor.
inline constexpr std::int64_t kMaxRayCount = 4096;

void describe(FieldVisitor& v, Scenario& scenario);

}  // namespace protean::sim::scenario
