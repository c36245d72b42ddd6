#include "sim/metrics/gain_schedule.hpp"

#include <cstring>

#include <catch2/catch.hpp>

using namespace protean::sim::metrics;

namespace {

/// The covariance recursion taken in full, as the filters took it before the schedule.
template <int N>
struct FullRecursion {
  Eigen::Matrix<double, N, N> F, Q, P;
  double r;
  Eigen::Matrix<double, N, 2> next() {
    P = F * P * F.transpose() + Q;
    const Eigen::Matrix2d S = P.template topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d S_inv = S.inverse();
    const Eigen::Matrix<double, N, 2> K = P.template leftCols<2>() * S_inv;
    P -= K * S * K.transpose();
    P = 0.5 * (P + P.transpose()).eval();
    return K;
  }
};

template <int N>
bool same_bits(const Eigen::Matrix<double, N, 2>& a, const Eigen::Matrix<double, N, 2>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * N * 2) == 0;
}

/// The constant-velocity model on [x, y, vx, vy] over t, PSD q.
void cv_model(double t, double q, Eigen::Matrix4d& F, Eigen::Matrix4d& Q) {
  F.setIdentity();
  F.topRightCorner<2, 2>() = t * Eigen::Matrix2d::Identity();
  Q.setZero();
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q * t * t * t / 3.0;
    Q(axis, axis + 2) = Q(axis + 2, axis) = q * t * t / 2.0;
    Q(axis + 2, axis + 2) = q * t;
  }
}

}  // namespace

TEST_CASE("a gain schedule's first gain worked by hand", "[metrics][adversary][filter]") {
  // F = I, Q = 0 on [x, y]: the predicted P is P0 = 2 I, S = P0 + r I = 3 I with r = 1,
  // K = P0 S^-1 = 2/3 I, and P after the update (1 - 2/3) 2 I = 2/3 I; the next gain is
  // (2/3) / (2/3 + 1) = 2/5.
  GainSchedule<2> schedule(Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero(), 1.0);
  schedule.start(2.0 * Eigen::Matrix2d::Identity());
  const Eigen::Matrix2d K1 = schedule.next();
  CHECK(K1(0, 0) == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(K1(0, 1) == 0.0);
  CHECK(K1(1, 1) == Approx(2.0 / 3.0).epsilon(1e-15));
  const Eigen::Matrix2d K2 = schedule.next();
  CHECK(K2(0, 0) == Approx(2.0 / 5.0).epsilon(1e-14));
}

TEST_CASE("a gain schedule replays its cycle with the full recursion's bits", "[metrics][adversary][filter]") {
  // The constant-velocity sniper's model at 20 Hz (PSDs 1e-4, 1e-3, 1e-2; 5 cm noise),
  // started from the two-point covariance: every gain of 6,000 updates is the full
  // recursion's, bit for bit, and each falls into a cycle within them.
  for (const double q : {1e-4, 1e-3, 1e-2}) {
    const double t = 0.05, r = 0.05 * 0.05;
    FullRecursion<4> full;
    cv_model(t, q, full.F, full.Q);
    full.r = r;
    full.P.setZero();
    for (int axis = 0; axis < 2; ++axis) {
      full.P(axis, axis) = r;
      full.P(axis, axis + 2) = full.P(axis + 2, axis) = r / t;
      full.P(axis + 2, axis + 2) = 2.0 * r / (t * t);
    }
    GainSchedule<4> schedule(full.F, full.Q, r);
    schedule.start(full.P);
    bool all_same = true;
    for (int n = 0; n < 6000; ++n) all_same = all_same && same_bits<4>(schedule.next(), full.next());
    CHECK(all_same);
    CHECK(schedule.cycle_length() > 0);
  }
}

TEST_CASE("a gain schedule with no cycle in sight computes every gain", "[metrics][adversary][filter]") {
  // Q = 0: P shrinks as 1 / n and never repeats; past kMaxLooked updates the schedule
  // stops looking and still gives the full recursion's gains.
  FullRecursion<2> full{Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity(), 1.0};
  GainSchedule<2> schedule(full.F, full.Q, full.r);
  schedule.start(full.P);
  bool all_same = true;
  const auto n = static_cast<int>(GainSchedule<2>::kMaxLooked) + 500;
  for (int i = 0; i < n; ++i) all_same = all_same && same_bits<2>(schedule.next(), full.next());
  CHECK(all_same);
  CHECK(schedule.cycle_length() == 0);
  // After n updates of K = P / (P + 1) from P = 1, P = 1 / (n + 1).
  CHECK(full.P(0, 0) == Approx(1.0 / (n + 1)).epsilon(1e-9));
}
