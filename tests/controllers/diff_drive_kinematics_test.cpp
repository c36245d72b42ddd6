#include "controllers/core/diff_drive_kinematics.hpp"

#include <catch2/catch.hpp>

using namespace protean::controllers;
using Catch::Matchers::WithinAbs;

TEST_CASE("wheel speeds and body commands convert both ways", "[controllers][kinematics]") {
  const DiffDriveGeometry geometry{0.05, 0.3};
  const WheelSpeeds speeds = wheel_speeds_for({0.25, 1.0}, geometry);
  CHECK_THAT(speeds.left_radps, WithinAbs((0.25 - 0.15) / 0.05, 1e-12));
  CHECK_THAT(speeds.right_radps, WithinAbs((0.25 + 0.15) / 0.05, 1e-12));
  const DriveCommand back = command_from(speeds, geometry);
  CHECK_THAT(back.v_mps, WithinAbs(0.25, 1e-12));
  CHECK_THAT(back.omega_radps, WithinAbs(1.0, 1e-12));
}

TEST_CASE("the command limiter bounds speed and acceleration", "[controllers][kinematics]") {
  CommandLimiter limiter({0.25, 1.0, 0.5, 2.0});
  const DriveCommand first = limiter.limit({1.0, 5.0}, 0.1);
  CHECK_THAT(first.v_mps, WithinAbs(0.05, 1e-12));
  CHECK_THAT(first.omega_radps, WithinAbs(0.2, 1e-12));
  DriveCommand last;
  for (int i = 0; i < 100; ++i) last = limiter.limit({1.0, -5.0}, 0.1);
  CHECK(last.v_mps == 0.25);
  CHECK(last.omega_radps == -1.0);
}
