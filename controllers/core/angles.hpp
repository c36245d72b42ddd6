#pragma once
// Degrees and radians. Scenario files and tables speak degrees; the code computes in
// radians. Each conversion is spelled one way, so that the same value converts to the
// same bits everywhere.

#include <numbers>

namespace protean::controllers {

/// `deg` degrees in radians, as deg * pi / 180.
constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
/// `rad` radians in degrees, as rad * 180 / pi.
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace protean::controllers
