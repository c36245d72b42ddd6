#include "sim/metrics/tracking_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "sim/metrics/position_update.hpp"

namespace protean::sim::metrics {

namespace {

constexpr double kTinyTurnRadps = 1e-9;     ///< below this an arc is a straight line
constexpr double kInitialTurnRateSd = 1.0;  ///< IMM: the turn rate's standard deviation at the start (rad/s)

double variance_of(const FilterNoise& noise) { return std::max(noise.measurement_m * noise.measurement_m, 1e-12); }

/// The continuous white-noise acceleration model's Q for one axis pair, PSD q (BLK 6.2.2):
/// q [[T^3/3, T^2/2], [T^2/2, T]] on (position, velocity).
Eigen::Matrix2d cv_q_block(double q, double t) {
  Eigen::Matrix2d block;
  block << t * t * t / 3.0, t * t / 2.0, t * t / 2.0, t;
  return q * block;
}

/// The two-point start (BLK 5.5.3) for one coordinate: position z1, velocity (z1 - z0)/T.
Eigen::Matrix2d two_point_covariance(double r, double t) {
  Eigen::Matrix2d block;
  block << r, r / t, r / t, 2.0 * r / (t * t);
  return block;
}

/// A measurement's innovation and its covariance.
struct Innovation {
  Eigen::Vector2d nu;
  Eigen::Matrix2d S, S_inv;
  /// The innovation's log-likelihood.
  double log_likelihood() const {
    return -0.5 * nu.dot(S_inv * nu) - std::log(2.0 * std::numbers::pi) - 0.5 * std::log(S.determinant());
  }
};

/// A Kalman update with the position measured (position_update.hpp), the state too.
template <int N>
Innovation update_position(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& P, const Eigen::Vector2d& z,
                           double r) {
  Innovation in;
  in.nu = z - x.template head<2>();
  x += update_position_covariance(P, r, in.S, in.S_inv) * in.nu;
  return in;
}

using State5 = Eigen::Matrix<double, 5, 1>;  // [x, y, vx, vy, omega]
using Covariance5 = Eigen::Matrix<double, 5, 5>;

/// Q on [x, y, vx, vy, omega]: white-noise acceleration of PSD `q_v` on each axis, and a
/// turn rate drifting with PSD `q_w`.
Covariance5 turn_state_q(double q_v, double q_w, double t) {
  Covariance5 Q = Covariance5::Zero();
  const Eigen::Matrix2d q = cv_q_block(q_v, t);
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q(0, 0);
    Q(axis, axis + 2) = Q(axis + 2, axis) = q(0, 1);
    Q(axis + 2, axis + 2) = q(1, 1);
  }
  Q(4, 4) = q_w * t;
  return Q;
}

/// The two-point start on [x, y, vx, vy, omega]: the turn rate 0, with a standard
/// deviation of kInitialTurnRateSd.
void turn_state_start(const Eigen::Vector2d& z0, const Eigen::Vector2d& z1, double r, double t, State5& x,
                      Covariance5& P) {
  x << z1, (z1 - z0) / t, 0.0;
  P.setZero();
  const Eigen::Matrix2d c = two_point_covariance(r, t);
  for (int axis = 0; axis < 2; ++axis) {
    P(axis, axis) = c(0, 0);
    P(axis, axis + 2) = P(axis + 2, axis) = c(0, 1);
    P(axis + 2, axis + 2) = c(1, 1);
  }
  P(4, 4) = kInitialTurnRateSd * kInitialTurnRateSd;
}

/// The coordinated turn over `t_s` (BLK 11.7.1), and its Jacobian.
State5 turn_step(const State5& s, double t, Covariance5* jacobian) {
  const double w = s(4);
  const double vx = s(2), vy = s(3);
  double a, b, da, db;  // sin(wT)/w, (1 - cos(wT))/w, and their derivatives in w
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  if (std::abs(w) < kTinyTurnRadps) {
    a = t;
    b = 0.5 * w * t * t;
    da = -w * t * t * t / 3.0;
    db = 0.5 * t * t;
  } else {
    a = sn / w;
    b = (1.0 - cs) / w;
    da = (t * cs * w - sn) / (w * w);
    db = (t * sn * w - (1.0 - cs)) / (w * w);
  }
  State5 next;
  next << s(0) + a * vx - b * vy, s(1) + b * vx + a * vy, cs * vx - sn * vy, sn * vx + cs * vy, w;
  if (jacobian) {
    Covariance5& F = *jacobian;
    F.setZero();
    F(0, 0) = 1.0;
    F(0, 2) = a;
    F(0, 3) = -b;
    F(0, 4) = da * vx - db * vy;
    F(1, 1) = 1.0;
    F(1, 2) = b;
    F(1, 3) = a;
    F(1, 4) = db * vx + da * vy;
    F(2, 2) = cs;
    F(2, 3) = -sn;
    F(2, 4) = -t * sn * vx - t * cs * vy;
    F(3, 2) = sn;
    F(3, 3) = cs;
    F(3, 4) = t * cs * vx - t * sn * vy;
    F(4, 4) = 1.0;
  }
  return next;
}

}  // namespace

std::string_view to_string(FilterModel model) {
  switch (model) {
    case FilterModel::kalman_cv:
      return "kalman_cv";
    case FilterModel::kalman_ca:
      return "kalman_ca";
    case FilterModel::ekf_ct:
      return "ekf_ct";
    case FilterModel::imm:
      return "imm";
  }
  return "?";
}

Eigen::Vector2d Motion::at(double t_s) const {
  if (turn && std::abs(omega_radps) >= kTinyTurnRadps) {
    const double sn = std::sin(omega_radps * t_s), cs = std::cos(omega_radps * t_s);
    return p_m + Eigen::Vector2d(sn * v_mps.x() - (1.0 - cs) * v_mps.y(), (1.0 - cs) * v_mps.x() + sn * v_mps.y()) /
                     omega_radps;
  }
  return p_m + v_mps * t_s + 0.5 * a_mps2 * t_s * t_s;
}

namespace {

/// One motion's positions every dt_s, times `weight`, written into `path` (or added to
/// what it holds): Motion::at at each step for a parabola, the arc stepped.
void weighted_motion_path(const Motion& motion, double weight, double dt_s, std::span<Eigen::Vector2d> path, bool add) {
  const double w = motion.omega_radps;
  auto put = [&](std::size_t i, const Eigen::Vector2d& p) {
    if (add) {
      path[i] += weight * p;
    } else {
      path[i] = weight * p;
    }
  };
  if (!(motion.turn && std::abs(w) >= kTinyTurnRadps)) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      const double t = static_cast<int>(i + 1) * dt_s;
      put(i, motion.p_m + motion.v_mps * t + 0.5 * motion.a_mps2 * t * t);
    }
    return;
  }
  const double sn = std::sin(w * dt_s);
  const double cs = std::cos(w * dt_s);
  const double a = sn / w;
  const double b = (1.0 - cs) / w;
  Eigen::Vector2d p = motion.p_m;
  Eigen::Vector2d v = motion.v_mps;
  for (std::size_t i = 0; i < path.size(); ++i) {
    // Each step's chord: (sin(w dt) v + (1 - cos(w dt)) v_left) / w, the velocity turned
    // by w dt after it.
    p += Eigen::Vector2d(a * v.x() - b * v.y(), b * v.x() + a * v.y());
    v = Eigen::Vector2d(cs * v.x() - sn * v.y(), sn * v.x() + cs * v.y());
    put(i, p);
  }
}

/// One motion's positions as weighted_motion_path gives them, to rounding: an arc's
/// velocity after step j is the start's turned by j w dt, stepped four at a time along four
/// chains (from the start turned by 0, 1, 2 and 3 steps), and its position
/// p0 + (v0_left - vj_left) / w, the arc's closed form.
void interleaved_motion_path(const Motion& motion, double weight, double dt_s, std::span<Eigen::Vector2d> path,
                             bool add) {
  const double w = motion.omega_radps;
  if (!(motion.turn && std::abs(w) >= kTinyTurnRadps)) {
    weighted_motion_path(motion, weight, dt_s, path, add);
    return;
  }
  const double sn = std::sin(w * dt_s), cs = std::cos(w * dt_s);
  // The turn by one, two and four steps.
  const double s2 = 2.0 * sn * cs, c2 = cs * cs - sn * sn;
  const double s4 = 2.0 * s2 * c2, c4 = c2 * c2 - s2 * s2;
  const Eigen::Vector2d v0 = motion.v_mps;
  auto turn = [](const Eigen::Vector2d& v, double c, double s) {
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  };
  // Chain q holds the velocity after steps q + 1, q + 5, q + 9, ...
  Eigen::Vector2d chain[4] = {turn(v0, cs, sn), turn(v0, c2, s2), turn(turn(v0, c2, s2), cs, sn), turn(v0, c4, s4)};
  const Eigen::Vector2d left0(-v0.y(), v0.x());
  const double scale = weight / w;
  const Eigen::Vector2d base = weight * motion.p_m;
  for (std::size_t i = 0; i < path.size(); i += 4) {
    for (std::size_t q = 0; q < 4 && i + q < path.size(); ++q) {
      const Eigen::Vector2d& v = chain[q];
      const Eigen::Vector2d p = base + scale * (left0 - Eigen::Vector2d(-v.y(), v.x()));
      path[i + q] = add ? Eigen::Vector2d(path[i + q] + p) : p;
      chain[q] = turn(v, c4, s4);
    }
  }
}

}  // namespace

void forecast_path_interleaved(const Forecast& forecast, double dt_s, std::span<Eigen::Vector2d> path) {
  interleaved_motion_path(forecast.motion[0], forecast.weight[0], dt_s, path, false);
  if (forecast.models > 1) interleaved_motion_path(forecast.motion[1], forecast.weight[1], dt_s, path, true);
}

void forecast_path(const Forecast& forecast, double dt_s, std::span<Eigen::Vector2d> path) {
  weighted_motion_path(forecast.motion[0], forecast.weight[0], dt_s, path, false);
  if (forecast.models > 1) weighted_motion_path(forecast.motion[1], forecast.weight[1], dt_s, path, true);
}

double stepping_error_bound_m(const Forecast& forecast, int steps, double dt_s) {
  // Each step rounds a few operations on quantities no larger than the motion's position,
  // its displacement and, on an arc, its radius (the chord's 1 - cos is exact to an ulp of
  // 1, divided by the turn rate): a few hundred ulps of their sum over 40 steps. The bound
  // is that sum times 1e-11, far above the rounding and far below the hit radius.
  const double t = steps * dt_s;
  double size = 1.0;
  for (int m = 0; m < forecast.models; ++m) {
    const Motion& motion = forecast.motion[static_cast<std::size_t>(m)];
    double motion_size = motion.p_m.norm() + motion.v_mps.norm() * t + motion.a_mps2.norm() * t * t;
    if (motion.turn && std::abs(motion.omega_radps) >= kTinyTurnRadps)
      motion_size += motion.v_mps.norm() / std::abs(motion.omega_radps);
    size += std::abs(forecast.weight[static_cast<std::size_t>(m)]) * motion_size;
  }
  return 1e-11 * static_cast<double>(std::max(steps, 1)) / 40.0 * size;
}

Eigen::Vector2d Forecast::at(double t_s) const {
  Eigen::Vector2d p = weight[0] * motion[0].at(t_s);
  for (int m = 1; m < models; ++m)
    p += weight[static_cast<std::size_t>(m)] * motion[static_cast<std::size_t>(m)].at(t_s);
  return p;
}

namespace {

/// The constant-velocity model's transition over `t` on [x, y, vx, vy].
Eigen::Matrix4d cv_transition(double t) {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F.topRightCorner<2, 2>() = t * Eigen::Matrix2d::Identity();
  return F;
}

/// Its process noise over `t`, PSD q on each axis.
Eigen::Matrix4d cv_process_noise(double q_psd, double t) {
  const Eigen::Matrix2d q = cv_q_block(q_psd, t);
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q(0, 0);
    Q(axis, axis + 2) = Q(axis + 2, axis) = q(0, 1);
    Q(axis + 2, axis + 2) = q(1, 1);
  }
  return Q;
}

/// The constant-acceleration model's transition over `t` on [x, y, vx, vy, ax, ay].
Eigen::Matrix<double, 6, 6> ca_transition(double t) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
  F.block<2, 2>(0, 2) = t * I;
  F.block<2, 2>(0, 4) = 0.5 * t * t * I;
  F.block<2, 2>(2, 4) = t * I;
  return F;
}

/// Its process noise over `t`: the continuous Wiener-process acceleration model (BLK
/// 6.2.3), PSD q on each axis.
Eigen::Matrix<double, 6, 6> ca_process_noise(double q_psd, double t) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  Eigen::Matrix3d q;
  q << std::pow(t, 5) / 20.0, std::pow(t, 4) / 8.0, std::pow(t, 3) / 6.0,  //
      std::pow(t, 4) / 8.0, std::pow(t, 3) / 3.0, t * t / 2.0,             //
      std::pow(t, 3) / 6.0, t * t / 2.0, t;
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) Q.block<2, 2>(2 * i, 2 * j) = q_psd * q(i, j) * I;
  }
  return Q;
}

/// The state's part of a Kalman update that measures the position with gain K.
template <int N>
void update_state(Eigen::Matrix<double, N, 1>& x, const Eigen::Matrix<double, N, 2>& K, const Eigen::Vector2d& z) {
  const Eigen::Vector2d nu = z - x.template head<2>();
  x += K * nu;
}

}  // namespace

KalmanCv::KalmanCv(const FilterNoise& noise)
    : noise_(noise),
      F_(cv_transition(noise.dt_s)),
      gains_(F_, cv_process_noise(noise.cv_q, noise.dt_s), variance_of(noise)) {
  x_.setZero();
}

void KalmanCv::update(const Eigen::Vector2d& z_m) {
  const double r = variance_of(noise_);
  const double t = noise_.dt_s;
  if (seen_ < 2) {
    if (seen_ == 0) {
      first_ = z_m;
    } else {
      x_ << z_m, (z_m - first_) / t;
      const Eigen::Matrix2d c = two_point_covariance(r, t);
      Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
      for (int axis = 0; axis < 2; ++axis) {
        P(axis, axis) = c(0, 0);
        P(axis, axis + 2) = P(axis + 2, axis) = c(0, 1);
        P(axis + 2, axis + 2) = c(1, 1);
      }
      gains_.start(P);
    }
    ++seen_;
    return;
  }
  x_ = F_ * x_;
  update_state(x_, gains_.next(), z_m);
}

Forecast KalmanCv::forecast() const {
  Forecast f;
  f.motion[0].p_m = x_.head<2>();
  f.motion[0].v_mps = x_.tail<2>();
  return f;
}

KalmanCa::KalmanCa(const FilterNoise& noise)
    : noise_(noise),
      F_(ca_transition(noise.dt_s)),
      gains_(F_, ca_process_noise(noise.ca_q, noise.dt_s), variance_of(noise)) {
  x_.setZero();
}

void KalmanCa::update(const Eigen::Vector2d& z_m) {
  const double r = variance_of(noise_);
  const double t = noise_.dt_s;
  if (seen_ < 3) {
    if (seen_ < 2) {
      earlier_[static_cast<std::size_t>(seen_)] = z_m;
    } else {
      // Three points: v = (z0 - 4 z1 + 3 z2) / 2T, a = (z0 - 2 z1 + z2) / T^2, and their
      // covariances from the measurements' (each coefficient vector times R).
      const Eigen::Vector2d& z0 = earlier_[0];
      const Eigen::Vector2d& z1 = earlier_[1];
      x_ << z_m, (z0 - 4.0 * z1 + 3.0 * z_m) / (2.0 * t), (z0 - 2.0 * z1 + z_m) / (t * t);
      const Eigen::Vector3d cp(0.0, 0.0, 1.0), cv(1.0 / (2 * t), -4.0 / (2 * t), 3.0 / (2 * t)),
          ca(1.0 / (t * t), -2.0 / (t * t), 1.0 / (t * t));
      const Eigen::Vector3d c[3] = {cp, cv, ca};
      Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) P.block<2, 2>(2 * i, 2 * j) = r * c[i].dot(c[j]) * Eigen::Matrix2d::Identity();
      }
      gains_.start(P);
    }
    ++seen_;
    return;
  }
  x_ = F_ * x_;
  update_state(x_, gains_.next(), z_m);
}

Forecast KalmanCa::forecast() const {
  Forecast f;
  f.motion[0].p_m = x_.head<2>();
  f.motion[0].v_mps = x_.segment<2>(2);
  f.motion[0].a_mps2 = x_.tail<2>();
  return f;
}

EkfCt::EkfCt(const FilterNoise& noise) : noise_(noise), Q_(turn_state_q(noise.ct_q, noise.turn_rate_q, noise.dt_s)) {
  x_.setZero();
  P_.setZero();
}

void EkfCt::update(const Eigen::Vector2d& z_m) {
  const double r = variance_of(noise_);
  const double t = noise_.dt_s;
  if (seen_ < 2) {
    if (seen_ == 0) first_ = z_m;
    if (seen_ == 1) turn_state_start(first_, z_m, r, t, x_, P_);
    ++seen_;
    return;
  }
  Covariance F;
  x_ = turn_step(x_, t, &F);
  P_ = F * P_ * F.transpose() + Q_;
  update_position(x_, P_, z_m, r);
}

Forecast EkfCt::forecast() const {
  Forecast f;
  f.motion[0].p_m = x_.head<2>();
  f.motion[0].v_mps = x_.segment<2>(2);
  f.motion[0].omega_radps = x_(4);
  f.motion[0].turn = true;
  return f;
}

ImmCvCt::ImmCvCt(const FilterNoise& noise)
    : noise_(noise),
      Q_{turn_state_q(noise.imm_cv_q, noise.turn_rate_q, noise.dt_s),
         turn_state_q(noise.ct_q, noise.turn_rate_q, noise.dt_s)} {
  stay_ = std::clamp(1.0 - noise.dt_s / noise.imm_sojourn_s, 0.0, 1.0);
  for (auto& x : x_) x.setZero();
  for (auto& P : P_) P.setZero();
}

void ImmCvCt::update(const Eigen::Vector2d& z_m) {
  const double r = variance_of(noise_);
  const double t = noise_.dt_s;
  if (seen_ < 2) {
    if (seen_ == 0) {
      first_ = z_m;
    } else {
      State x;
      Covariance P;
      turn_state_start(first_, z_m, r, t, x, P);
      x_ = {x, x};
      P_ = {P, P};
    }
    ++seen_;
    return;
  }
  // Mixing (the models' estimates blended by the chance of having come from each).
  const double pi[2][2] = {{stay_, 1.0 - stay_}, {1.0 - stay_, stay_}};
  std::array<double, 2> c{};
  for (int j = 0; j < 2; ++j) c[j] = pi[0][j] * mu_[0] + pi[1][j] * mu_[1];
  std::array<State, 2> x0;
  std::array<Covariance, 2> P0;
  for (int j = 0; j < 2; ++j) {
    const double w0 = c[j] > 0.0 ? pi[0][j] * mu_[0] / c[j] : 0.5;
    const double w1 = 1.0 - w0;
    x0[j] = w0 * x_[0] + w1 * x_[1];
    const State d0 = x_[0] - x0[j], d1 = x_[1] - x0[j];
    P0[j] = w0 * (P_[0] + d0 * d0.transpose()) + w1 * (P_[1] + d1 * d1.transpose());
  }
  // Each model's filter from its mixed start.
  std::array<double, 2> log_likelihood{};
  for (int j = 0; j < 2; ++j) {
    const Covariance& Q = Q_[static_cast<std::size_t>(j)];
    Covariance F;
    State x;
    if (j == 0) {
      F.setIdentity();
      F(0, 2) = F(1, 3) = t;
      x = F * x0[j];
    } else {
      x = turn_step(x0[j], t, &F);
    }
    Covariance P = F * P0[j] * F.transpose() + Q;
    log_likelihood[j] = update_position(x, P, z_m, r).log_likelihood();
    x_[j] = x;
    P_[j] = P;
  }
  // The models' probabilities, from their likelihoods (in logs: a model far off would
  // underflow).
  const double top = std::max(log_likelihood[0], log_likelihood[1]);
  double total = 0.0;
  for (int j = 0; j < 2; ++j) {
    mu_[j] = c[j] * std::exp(log_likelihood[j] - top);
    total += mu_[j];
  }
  for (auto& m : mu_) m = total > 0.0 ? m / total : 0.5;
}

Forecast ImmCvCt::forecast() const {
  Forecast f;
  f.models = 2;
  for (int j = 0; j < 2; ++j) {
    Motion& m = f.motion[static_cast<std::size_t>(j)];
    m.p_m = x_[j].head<2>();
    m.v_mps = x_[j].segment<2>(2);
    m.turn = j == 1;
    m.omega_radps = j == 1 ? x_[j](4) : 0.0;
    f.weight[static_cast<std::size_t>(j)] = mu_[j];
  }
  return f;
}

TrackingFilter::TrackingFilter(FilterModel model, const FilterNoise& noise)
    : model_(model),
      filter_(model == FilterModel::kalman_cv   ? decltype(filter_)(KalmanCv(noise))
              : model == FilterModel::kalman_ca ? decltype(filter_)(KalmanCa(noise))
              : model == FilterModel::ekf_ct    ? decltype(filter_)(EkfCt(noise))
                                                : decltype(filter_)(ImmCvCt(noise))) {}

void TrackingFilter::update(const Eigen::Vector2d& z_m) {
  std::visit([&](auto& f) { f.update(z_m); }, filter_);
}

bool TrackingFilter::ready() const {
  return std::visit([](const auto& f) { return f.ready(); }, filter_);
}

Forecast TrackingFilter::forecast() const {
  return std::visit([](const auto& f) { return f.forecast(); }, filter_);
}

}  // namespace protean::sim::metrics
