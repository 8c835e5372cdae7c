// Twin of dop853.py (see dop853.hpp).
#include "dop853.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "bases.hpp"

namespace uaplan {

namespace {

Resimulation failed(const Matrix& X, long evaluations, const char* message) {
  return Resimulation{X, Vector(), Matrix(), evaluations, std::string(message)};
}

}  // namespace

Resimulation resimulate(ControlSystem& system, const Matrix& C, int basis_kind, const Vector& basis_params, double T,
                        const Vector& x0, double rtol, double atol, const Vector& samples, const Matrix& A,
                        const Vector& Bw, const Vector& Cn, const Vector& E3, const Vector& E5, const Matrix& D,
                        bool torque, long max_steps, double max_seconds) {
  const Index n = system.state_dim();
  check_code(basis_kind, BASIS_KIND_COUNT, "basis kind");
  const auto started = std::chrono::steady_clock::now();
  long taken = 0;  // step attempts, accepted or rejected, against max_steps
  const Index stages = Bw.size();      // 12
  const Index extended = Cn.size();    // 16
  const Index nf = C.cols();
  Vector phi(nf), u(system.control_dim());
  long nfev = 0;
  auto rhs = [&](double t, const Vector& x, Vector& dx) {
    basis_values(basis_kind, basis_params, T, t, phi);
    u.noalias() = C * phi;
    system.dynamics(x, u, dx, false, false);
    ++nfev;
  };
  auto rms = [](const Vector& v) { return v.norm() / std::sqrt(static_cast<double>(v.size())); };
  const Index K = samples.size();
  Matrix X(K, n), TAU(torque ? K : 0, system.control_dim());
  X.setConstant(std::numeric_limits<double>::quiet_NaN());
  std::vector<Vector> k(extended + 1, Vector(n));
  Vector y = x0, f(n), y_new(n), f_new(n), scale(n), dy(n), err5(n), err3(n), ys(n), dummy(n), out(n);
  Vector delta(n);
  rhs(0.0, y, f);
  // initial step (Hairer, Norsett & Wanner II.4; scipy's select_initial_step, order 7)
  scale = (atol + y.array().abs() * rtol).matrix();
  const double d0 = rms((y.array() / scale.array()).matrix()), d1 = rms((f.array() / scale.array()).matrix());
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, T);
  Vector y1 = y + h0 * f, f1(n);
  rhs(h0, y1, f1);
  const double d2 = rms(((f1 - f).array() / scale.array()).matrix()) / h0;
  const double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? std::max(1e-6, h0 * 1e-3)
                                                : std::pow(0.01 / std::max(d1, d2), 1.0 / 8.0);
  double h_abs = std::min({100 * h0, h1, T});
  double t = 0.0;
  Index next = 0;  // next sample to fill
  const double exponent = -1.0 / 8.0, safety = 0.9, min_factor = 0.2, max_factor = 10.0;
  Matrix F(7, n);
  while (t < T) {
    const double min_step = 10 * std::abs(std::nextafter(t, std::numeric_limits<double>::infinity()) - t);
    if (h_abs < min_step) h_abs = min_step;
    bool accepted = false, rejected = false;
    double h = 0.0, t_new = 0.0;
    while (!accepted) {
      if (h_abs < min_step) return failed(X, nfev, "required step size is less than spacing between numbers");
      if (++taken > max_steps) return failed(X, nfev, "step budget exceeded");
      if (taken % kSignalInterval == 0) {
        check_signals();
        const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - started;
        if (spent.count() > max_seconds) return failed(X, nfev, "time budget exceeded");
      }
      h = h_abs;
      t_new = t + h;
      if (t_new > T) t_new = T;
      h = t_new - t;
      h_abs = std::abs(h);
      k[0] = f;
      for (Index st = 1; st < stages; ++st) {
        dy.setZero();
        for (Index j = 0; j < st; ++j) dy += A(st, j) * k[j];
        ys = y + h * dy;
        rhs(t + Cn[st] * h, ys, k[st]);
      }
      dy.setZero();
      for (Index j = 0; j < stages; ++j) dy += Bw[j] * k[j];
      y_new = y + h * dy;
      rhs(t + h, y_new, f_new);
      k[stages] = f_new;
      if (!y_new.allFinite()) return failed(X, nfev, "the motion is not finite");
      scale = (atol + y.array().abs().max(y_new.array().abs()) * rtol).matrix();
      err5.setZero();
      err3.setZero();
      for (Index j = 0; j <= stages; ++j) {
        err5 += E5[j] * k[j];
        err3 += E3[j] * k[j];
      }
      const double e5 = (err5.array() / scale.array()).matrix().squaredNorm();
      const double e3 = (err3.array() / scale.array()).matrix().squaredNorm();
      double error_norm = 0.0;
      if (e5 != 0.0 || e3 != 0.0) error_norm = h_abs * e5 / std::sqrt((e5 + 0.01 * e3) * n);
      if (error_norm < 1) {
        double factor = error_norm == 0 ? max_factor : std::min(max_factor, safety * std::pow(error_norm, exponent));
        if (rejected) factor = std::min(1.0, factor);
        h_abs *= factor;
        accepted = true;
      } else {
        h_abs *= std::max(min_factor, safety * std::pow(error_norm, exponent));
        rejected = true;
      }
    }
    if (next < K && samples[next] <= t_new) {  // dense output of this step (3 extra stages)
      for (Index st = stages + 1; st < extended; ++st) {
        dy.setZero();
        for (Index j = 0; j < st; ++j) dy += A(st, j) * k[j];
        ys = y + h * dy;
        rhs(t + Cn[st] * h, ys, k[st]);
      }
      delta = y_new - y;
      F.row(0) = delta.transpose();
      F.row(1) = (h * k[0] - delta).transpose();
      F.row(2) = (2 * delta - h * (f_new + k[0])).transpose();
      for (Index r = 0; r < 4; ++r) {
        dy.setZero();
        for (Index j = 0; j < extended; ++j) dy += D(r, j) * k[j];
        F.row(3 + r) = (h * dy).transpose();
      }
      while (next < K && samples[next] <= t_new) {
        const double xi = (samples[next] - t) / h, factors[2] = {xi, 1 - xi};
        for (Index c = 0; c < n; ++c) {  // reversed(F), times x and (1 - x) alternately
          double value = 0.0;
          for (Index i = 0; i < 7; ++i) value = (value + F(6 - i, c)) * factors[i % 2];
          X(next, c) = value + y[c];
        }
        if (torque) out = X.row(next).transpose();
        if (torque) {
          basis_values(basis_kind, basis_params, T, samples[next], phi);
          u.noalias() = C * phi;
          system.dynamics(out, u, dummy, false, true);
          TAU.row(next) = system.tau().transpose();
        }
        ++next;
      }
    }
    t = t_new;
    y = y_new;
    f = f_new;
  }
  return Resimulation{X, y, TAU, nfev, std::string()};
}

}  // namespace uaplan
