// Compiled end-point map of uaplan: the same computation as the Python reference kernel in
// end_point_map.py (explicit Runge-Kutta on the PFL system (5) with the exact discrete
// sensitivities and the penalty/regularization integrals), without the per-stage Python cost.
//
// The Pinocchio model is rebuilt here from its joints, placements and inertias (passed from the
// Python model), so no Pinocchio object crosses the language boundary and the module does not
// depend on the binary interface of the installed Pinocchio: only its headers are used.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <limits>
#include <stdexcept>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>

namespace py = pybind11;
using Eigen::Index;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;
using IndexVector = std::vector<Index>;

namespace {

// The codes shared with Python: defined here only, exported as the module's JOINT_KINDS,
// BOUND_KINDS and BASIS_KINDS (names as uaplan uses them), which uaplan/kernel.py maps names
// through and checks at import.  An unknown code raises; no branch reads it as another kind.
enum JointKind { REVOLUTE = 0, PRISMATIC = 1, CONTINUOUS = 2 };
enum BoundKind { STATE = 0, CONTROL = 1, TORQUE = 2 };
enum BasisKind { FOURIER = 0, LEGENDRE = 1, BSPLINE = 2 };

void check_code(int code, int count, const char* what) {
  if (code < 0 || code >= count)
    throw std::invalid_argument(std::string("unknown ") + what + " code " + std::to_string(code));
}

double softplus(double z) { return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z))); }

double sigmoid(double z) {
  if (z >= 0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

class Kernel {
 public:
  Kernel(const std::vector<int>& kinds, const Matrix& axes, const std::vector<int>& parents,
         const std::vector<Matrix>& placements, const Vector& masses, const Matrix& levers,
         const std::vector<Matrix>& rotational_inertias, const Vector& gravity, const Vector& damping,
         const IndexVector& idx_a, const IndexVector& idx_b, const IndexVector& pos_in_x,
         const IndexVector& vel_in_x, const IndexVector& idx_q)
      : idx_a_(idx_a), idx_b_(idx_b), pos_in_x_(pos_in_x), vel_in_x_(vel_in_x), idx_q_(idx_q),
        kinds_(kinds) {
    const std::size_t joints = kinds.size();
    for (std::size_t j = 0; j < joints; ++j) {
      const Eigen::Vector3d axis = axes.row(j).transpose();
      pinocchio::SE3 placement(Eigen::Matrix3d(placements[j].topLeftCorner<3, 3>()),
                               Eigen::Vector3d(placements[j].topRightCorner<3, 1>()));
      pinocchio::JointIndex id;
      const std::string name = "joint" + std::to_string(j + 1);
      check_code(kinds[j], 3, "joint kind");
      if (kinds[j] == REVOLUTE)
        id = model_.addJoint(parents[j], pinocchio::JointModelRevoluteUnaligned(axis), placement, name);
      else if (kinds[j] == PRISMATIC)
        id = model_.addJoint(parents[j], pinocchio::JointModelPrismaticUnaligned(axis), placement, name);
      else if (kinds[j] == CONTINUOUS)
        id = model_.addJoint(parents[j], pinocchio::JointModelRevoluteUnboundedUnaligned(axis), placement, name);
      else
        throw std::invalid_argument("unknown joint kind");
      model_.appendBodyToJoint(id, pinocchio::Inertia(masses[j], levers.row(j).transpose(),
                                                      Eigen::Matrix3d(rotational_inertias[j])));
    }
    model_.gravity.linear(gravity);
    data_ = pinocchio::Data(model_);
    nv_ = model_.nv;
    n_ = 2 * nv_;
    m_ = static_cast<Index>(idx_a.size());
    nb_ = static_cast<Index>(idx_b.size());
    damping_b_.resize(nb_);
    for (Index k = 0; k < nb_; ++k) damping_b_[k] = damping[idx_b[k]];
    damping_a_.resize(m_);
    for (Index k = 0; k < m_; ++k) damping_a_[k] = damping[idx_a[k]];
    tau_.resize(m_);
    dtau_dx_ = Matrix::Zero(m_, n_);
    dtau_du_ = Matrix::Zero(m_, m_);
    Maa_.resize(m_, m_);
    q_ = Vector::Zero(model_.nq);
    acc_ = Vector::Zero(nv_);
    theta_.resize(nv_);
    v_.resize(nv_);
    A_ = Matrix::Zero(n_, n_);
    for (Index k = 0; k < m_; ++k) A_(k, m_ + k) = 1.0;
    for (Index k = 0; k < nb_; ++k) A_(2 * m_ + k, 2 * m_ + nb_ + k) = 1.0;
    B_ = Matrix::Zero(n_, m_);
    for (Index k = 0; k < m_; ++k) B_(m_ + k, k) = 1.0;
    // work buffers of dynamics(), sized once so that the integration loop allocates nothing
    Mbb_.resize(nb_, nb_);
    Mba_.resize(nb_, m_);
    rhs_.resize(nb_);
    ddq_b_.resize(nb_);
    R_.resize(nb_, 2 * nv_ + m_);
    sol_.resize(nb_, 2 * nv_ + m_);
  }

  Index state_dim() const { return n_; }

  // x' and, when jacobian, A = d(f + G u)/dx and B = G, into A_ and B_.  With torque, also the
  // actuator torques tau of (3) into tau_ and, when jacobian, d tau/dx and d tau/du (see
  // ControlSystem.torque_and_jacobians).
  void dynamics(const Vector& x, const Vector& u, Vector& dx, bool jacobian, bool torque = false) {
    for (Index i = 0; i < nv_; ++i) {
      theta_[i] = x[pos_in_x_[i]];
      v_[i] = x[vel_in_x_[i]];
    }
    for (std::size_t j = 0; j < kinds_.size(); ++j) {
      const Index iq = idx_q_[j];
      if (kinds_[j] == CONTINUOUS) {
        q_[iq] = std::cos(theta_[j]);
        q_[iq + 1] = std::sin(theta_[j]);
      } else {
        q_[iq] = theta_[j];
      }
    }
    acc_.setZero();
    for (Index k = 0; k < m_; ++k) acc_[idx_a_[k]] = u[k];
    pinocchio::crba(model_, data_, q_);
    data_.M.triangularView<Eigen::StrictlyLower>() = data_.M.transpose().triangularView<Eigen::StrictlyLower>();
    const Vector& h = pinocchio::rnea(model_, data_, q_, v_, acc_);  // data_.tau
    for (Index r = 0; r < nb_; ++r) {
      for (Index c = 0; c < nb_; ++c) Mbb_(r, c) = data_.M(idx_b_[r], idx_b_[c]);
      for (Index c = 0; c < m_; ++c) Mba_(r, c) = data_.M(idx_b_[r], idx_a_[c]);
      rhs_[r] = h[idx_b_[r]] + damping_b_[r] * v_[idx_b_[r]];
    }
    factor_.compute(Mbb_);
    ddq_b_ = -factor_.solve(rhs_);
    const Vector& ddq_b = ddq_b_;
    if (torque) {
      // h = M[:, a] u + N, so tau_a = h_a + M_ab ddq_b + eps_a dq_a; M_ab = M_ba^T
      for (Index k = 0; k < m_; ++k) {
        tau_[k] = h[idx_a_[k]] + damping_a_[k] * v_[idx_a_[k]];
        for (Index r = 0; r < nb_; ++r) tau_[k] += Mba_(r, k) * ddq_b[r];
        if (jacobian)
          for (Index c = 0; c < m_; ++c) Maa_(k, c) = data_.M(idx_a_[k], idx_a_[c]);
      }
    }
    dx.resize(n_);
    for (Index k = 0; k < m_; ++k) {
      dx[k] = x[m_ + k];
      dx[m_ + k] = u[k];
    }
    for (Index k = 0; k < nb_; ++k) {
      dx[2 * m_ + k] = x[2 * m_ + nb_ + k];
      dx[2 * m_ + nb_ + k] = ddq_b[k];
    }
    if (!jacobian) return;
    for (Index k = 0; k < nb_; ++k) acc_[idx_b_[k]] = ddq_b[k];
    pinocchio::computeRNEADerivatives(model_, data_, q_, v_, acc_);
    for (Index r = 0; r < nb_; ++r) {
      for (Index c = 0; c < nv_; ++c) {
        R_(r, c) = data_.dtau_dq(idx_b_[r], c);
        R_(r, nv_ + c) = data_.dtau_dv(idx_b_[r], c);
      }
      R_(r, nv_ + idx_b_[r]) += damping_b_[r];
      R_.block(r, 2 * nv_, 1, m_) = Mba_.row(r);
    }
    sol_ = -factor_.solve(R_);
    const Eigen::MatrixXd& sol = sol_;
    for (Index r = 0; r < nb_; ++r) {
      const Index row = 2 * m_ + nb_ + r;
      for (Index c = 0; c < nv_; ++c) {
        A_(row, pos_in_x_[c]) = sol(r, c);
        A_(row, vel_in_x_[c]) = sol(r, nv_ + c);
      }
      for (Index c = 0; c < m_; ++c) B_(row, c) = sol(r, 2 * nv_ + c);
    }
    if (!torque) return;
    for (Index k = 0; k < m_; ++k) {
      const Index a = idx_a_[k];
      for (Index c = 0; c < nv_; ++c) {
        double dq = data_.dtau_dq(a, c), dv = data_.dtau_dv(a, c);
        for (Index r = 0; r < nb_; ++r) {
          dq += Mba_(r, k) * sol(r, c);
          dv += Mba_(r, k) * sol(r, nv_ + c);
        }
        dtau_dx_(k, pos_in_x_[c]) = dq;
        dtau_dx_(k, vel_in_x_[c]) = dv;
      }
      dtau_dx_(k, vel_in_x_[a]) += damping_a_[k];
      for (Index c = 0; c < m_; ++c) {
        double du = Maa_(k, c);
        for (Index r = 0; r < nb_; ++r) du += Mba_(r, k) * sol(r, 2 * nv_ + c);
        dtau_du_(k, c) = du;
      }
    }
  }

  // Explicit Runge-Kutta over `steps` steps; see EndPointMap._integrate for the meaning.
  py::tuple integrate(const Matrix& U, const Matrix& phi, const Matrix& a, const Vector& b, double h,
                      const Vector& x0, const std::vector<int>& pen_kind, const IndexVector& pen_index,
                      const Vector& lower, const Vector& upper, double beta, bool jacobian,
                      bool state_sensitivity) {
    const Index stages = b.size();
    const Index steps = U.rows() / stages;
    const Index nf = phi.cols();
    // sensitivity columns: d/dx0 first when asked for (lead of them), then d/dlambda
    const Index lead = (jacobian && state_sensitivity) ? n_ : 0;
    const Index s = lead + m_ * nf;
    const Index nbounds = static_cast<Index>(pen_index.size());
    bool torque = false;
    for (int kind : pen_kind) {
      check_code(kind, 3, "bound kind");
      torque = torque || kind == TORQUE;
    }
    Vector grad_u(m_);
    Matrix X(steps + 1, n_);
    X.setConstant(std::numeric_limits<double>::quiet_NaN());
    Vector x = x0;
    X.row(0) = x.transpose();
    Matrix S = Matrix::Zero(n_, jacobian ? s : 0);
    if (lead) S.leftCols(lead).setIdentity();
    double pen = 0.0, reg = 0.0;
    Vector dpen = Vector::Zero(jacobian ? s : 0), dreg = Vector::Zero(jacobian ? s : 0);
    std::vector<Vector> ks(stages, Vector(n_));
    std::vector<Matrix> dks(jacobian ? stages : 0, Matrix(n_, s));
    Vector xs(n_), dx_sum(n_), grad(n_), u(m_);
    Matrix Ss(n_, jacobian ? s : 0), dS_sum(n_, jacobian ? s : 0);
    for (Index k = 0; k < steps; ++k) {
      if (k % kSignalInterval == 0) check_signals();  // Ctrl-C stops a long integration
      dx_sum.setZero();
      if (jacobian) dS_sum.setZero();
      for (Index i = 0; i < stages; ++i) {
        xs = x;
        if (jacobian) Ss = S;
        for (Index j = 0; j < i; ++j) {
          const double ha = h * a(i, j);
          if (ha == 0.0) continue;
          xs += ha * ks[j];
          if (jacobian) Ss += ha * dks[j];
        }
        const Index row = k * stages + i;
        u = U.row(row).transpose();
        const double w = b[i];
        dynamics(xs, u, ks[i], jacobian, torque && w != 0.0);
        if (jacobian) {
          Matrix& dk = dks[i];
          // A = d(x')/dx: the rows of q_a', q_a'', q_b' select velocities (or vanish); only the
          // nb rows of the passive accelerations are a product
          dk.topRows(m_) = Ss.middleRows(m_, m_);
          dk.middleRows(m_, m_).setZero();
          dk.middleRows(2 * m_, nb_) = Ss.bottomRows(nb_);
          dk.bottomRows(nb_).noalias() = A_.bottomRows(nb_) * Ss;
          for (Index c = 0; c < m_; ++c)
            dk.middleCols(lead + c * nf, nf).noalias() += B_.col(c) * phi.row(row);
          if (w != 0.0) {
            dS_sum += w * dk;
            dreg.noalias() += (2.0 * w) * (Ss.transpose() * xs);
          }
        }
        if (w != 0.0) {
          dx_sum += w * ks[i];
          reg += w * xs.squaredNorm();
          if (nbounds) {
            double value = 0.0;
            grad.setZero();
            grad_u.setZero();
            for (Index p = 0; p < nbounds; ++p) {
              const Index idx = pen_index[p];
              const double z = pen_kind[p] == STATE ? xs[idx] : pen_kind[p] == CONTROL ? u[idx] : tau_[idx];
              const double up = beta * (z - upper[p]), lo = beta * (lower[p] - z);
              value += (softplus(up) + softplus(lo)) / beta;
              if (!jacobian) continue;
              const double dz = sigmoid(up) - sigmoid(lo);
              if (pen_kind[p] == STATE) {
                grad[idx] += dz;
              } else if (pen_kind[p] == CONTROL) {
                grad_u[idx] += dz;
              } else {  // TORQUE: the codes were checked before the loop
                grad.noalias() += dz * dtau_dx_.row(idx).transpose();
                grad_u.noalias() += dz * dtau_du_.row(idx).transpose();
              }
            }
            pen += w * value;
            if (jacobian) {
              dpen.noalias() += w * (Ss.transpose() * grad);
              // du/dlambda = P(t): control c's block is phi(t)^T
              for (Index c = 0; c < m_; ++c)
                if (grad_u[c] != 0.0) dpen.segment(lead + c * nf, nf) += (w * grad_u[c]) * phi.row(row).transpose();
            }
          }
        }
      }
      x += h * dx_sum;
      if (jacobian) S += h * dS_sum;
      X.row(k + 1) = x.transpose();
      if (!x.allFinite()) {
        X.bottomRows(steps - k - 1).setConstant(std::numeric_limits<double>::quiet_NaN());
        break;
      }
    }
    if (!jacobian) return py::make_tuple(X, py::none(), h * pen, h * reg, py::none(), py::none());
    return py::make_tuple(X, S, h * pen, h * reg, Vector(h * dpen), Vector(h * dreg));
  }

  // x' = f(x) + G(x) u at one state (for the verification's spot check against the Python model).
  Vector derivative(const Vector& x, const Vector& u) {
    Vector dx(n_);
    dynamics(x, u, dx, false, false);
    return dx;
  }

  // The dense re-simulation of verification.py in compiled form: scipy's DOP853 (adaptive steps,
  // error estimate of orders 5 and 3, 7th-order dense output; tableau passed from
  // uaplan/dop853.py, scipy's numbers) under the continuous control u(t) = C phi(t), with the
  // states (and, when asked, the torques) at the sorted sample times.  Returns (X samples, x(T),
  // tau samples or None, function evaluations, message or None when it failed).
  py::tuple resimulate(const Matrix& C, int basis_kind, const Vector& basis_params, double T, const Vector& x0,
                       double rtol, double atol, const Vector& samples, const Matrix& A, const Vector& Bw,
                       const Vector& Cn, const Vector& E3, const Vector& E5, const Matrix& D, bool torque,
                       long max_steps, double max_seconds) {
    check_code(basis_kind, 3, "basis kind");
    const auto started = std::chrono::steady_clock::now();
    long taken = 0;  // step attempts, accepted or rejected, against max_steps
    const Index stages = Bw.size();      // 12
    const Index extended = Cn.size();    // 16
    const Index nf = C.cols();
    Vector phi(nf), u(m_);
    long nfev = 0;
    auto rhs = [&](double t, const Vector& x, Vector& dx) {
      basis_values(basis_kind, basis_params, T, t, phi);
      u.noalias() = C * phi;
      dynamics(x, u, dx, false, false);
      ++nfev;
    };
    auto rms = [](const Vector& v) { return v.norm() / std::sqrt(static_cast<double>(v.size())); };
    const Index K = samples.size();
    Matrix X(K, n_), TAU(torque ? K : 0, m_);
    X.setConstant(std::numeric_limits<double>::quiet_NaN());
    std::vector<Vector> k(extended + 1, Vector(n_));
    Vector y = x0, f(n_), y_new(n_), f_new(n_), scale(n_), dy(n_), err5(n_), err3(n_), ys(n_), dummy(n_), out(n_);
    Vector delta(n_);
    rhs(0.0, y, f);
    // initial step (Hairer, Norsett & Wanner II.4; scipy's select_initial_step, order 7)
    scale = (atol + y.array().abs() * rtol).matrix();
    const double d0 = rms((y.array() / scale.array()).matrix()), d1 = rms((f.array() / scale.array()).matrix());
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, T);
    Vector y1 = y + h0 * f, f1(n_);
    rhs(h0, y1, f1);
    const double d2 = rms(((f1 - f).array() / scale.array()).matrix()) / h0;
    const double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? std::max(1e-6, h0 * 1e-3)
                                                  : std::pow(0.01 / std::max(d1, d2), 1.0 / 8.0);
    double h_abs = std::min({100 * h0, h1, T});
    double t = 0.0;
    Index next = 0;  // next sample to fill
    const double exponent = -1.0 / 8.0, safety = 0.9, min_factor = 0.2, max_factor = 10.0;
    Matrix F(7, n_);
    while (t < T) {
      const double min_step = 10 * std::abs(std::nextafter(t, std::numeric_limits<double>::infinity()) - t);
      if (h_abs < min_step) h_abs = min_step;
      bool accepted = false, rejected = false;
      double h = 0.0, t_new = 0.0;
      while (!accepted) {
        if (h_abs < min_step) return failed(X, "required step size is less than spacing between numbers", nfev);
        if (++taken > max_steps) return failed(X, "step budget exceeded", nfev);
        if (taken % kSignalInterval == 0) {
          check_signals();
          const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - started;
          if (spent.count() > max_seconds) return failed(X, "time budget exceeded", nfev);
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
        if (!y_new.allFinite()) return failed(X, "the motion is not finite", nfev);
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
        if (e5 != 0.0 || e3 != 0.0) error_norm = h_abs * e5 / std::sqrt((e5 + 0.01 * e3) * n_);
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
          for (Index c = 0; c < n_; ++c) {  // reversed(F), times x and (1 - x) alternately
            double value = 0.0;
            for (Index i = 0; i < 7; ++i) value = (value + F(6 - i, c)) * factors[i % 2];
            X(next, c) = value + y[c];
          }
          if (torque) out = X.row(next).transpose();
          if (torque) {
            basis_values(basis_kind, basis_params, T, samples[next], phi);
            u.noalias() = C * phi;
            dynamics(out, u, dummy, false, true);
            TAU.row(next) = tau_.transpose();
          }
          ++next;
        }
      }
      t = t_new;
      y = y_new;
      f = f_new;
    }
    py::object tau_out = torque ? py::object(py::cast(TAU)) : py::object(py::none());
    return py::make_tuple(X, y, tau_out, nfev, py::none());
  }

 private:
  // Step or stage loops look for a pending Ctrl-C (Python's signal handler) this often.
  static constexpr Index kSignalInterval = 256;
  static void check_signals() {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

  static py::tuple failed(const Matrix& X, const char* message, long nfev) {
    return py::make_tuple(X, py::none(), py::none(), nfev, std::string(message));
  }

  // phi(t) of uaplan/bases: 0 Fourier (params: omega), 1 Legendre, 2 cubic B-spline (params: the
  // clamped knot vector).  The size is phi's.
  static void basis_values(int kind, const Vector& params, double T, double t, Vector& phi) {
    const Index nf = phi.size();
    if (kind == FOURIER) {
      const double omega = params[0];
      phi[0] = 1.0;
      for (Index k = 1; 2 * k < nf + 1; ++k) {
        phi[2 * k - 1] = std::sin(k * omega * t);
        phi[2 * k] = std::cos(k * omega * t);
      }
    } else if (kind == LEGENDRE) {
      const double s = 2.0 * t / T - 1.0;
      phi[0] = 1.0;
      if (nf > 1) phi[1] = s;
      for (Index k = 1; k + 1 < nf; ++k) phi[k + 1] = ((2 * k + 1) * s * phi[k] - k * phi[k - 1]) / (k + 1);
    } else {  // BSPLINE (the code was checked on entry): Cox-de Boor on the span of t (The NURBS
              // Book, A2.2), degree 3
      const Vector& U = params;
      const int p = 3;
      const Index n = U.size() - p - 1;  // functions
      const double x = std::min(std::max(t, U[p]), U[n]);
      Index span = n - 1;
      if (x < U[n]) {
        span = p;
        while (span < n - 1 && !(U[span] <= x && x < U[span + 1])) ++span;
      }
      double N[p + 1], left[p + 1], right[p + 1];
      N[0] = 1.0;
      for (int j = 1; j <= p; ++j) {
        left[j] = x - U[span + 1 - j];
        right[j] = U[span + j] - x;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
          const double temp = N[r] / (right[r + 1] + left[j - r]);
          N[r] = saved + right[r + 1] * temp;
          saved = left[j - r] * temp;
        }
        N[j] = saved;
      }
      phi.setZero();
      for (int j = 0; j <= p; ++j) phi[span - p + j] = N[j];
    }
  }

  pinocchio::Model model_;
  pinocchio::Data data_;
  IndexVector idx_a_, idx_b_, pos_in_x_, vel_in_x_, idx_q_;
  std::vector<int> kinds_;
  Index nv_ = 0, n_ = 0, m_ = 0, nb_ = 0;
  Vector damping_b_, damping_a_, q_, acc_, theta_, v_, tau_;
  Matrix A_, B_, dtau_dx_, dtau_du_;
  Eigen::MatrixXd Maa_;
  Eigen::MatrixXd Mbb_, Mba_, R_, sol_;
  Vector rhs_, ddq_b_;
  Eigen::LDLT<Eigen::MatrixXd> factor_;
};

}  // namespace

PYBIND11_MODULE(_kernel, module) {
  module.doc() = "Compiled end-point map of uaplan (see end_point_map.py for the reference kernel).";
  py::dict joints, bounds, bases;
  joints["revolute"] = int(REVOLUTE);
  joints["prismatic"] = int(PRISMATIC);
  joints["continuous"] = int(CONTINUOUS);
  bounds["state"] = int(STATE);
  bounds["control"] = int(CONTROL);
  bounds["torque"] = int(TORQUE);
  bases["fourier"] = int(FOURIER);
  bases["legendre"] = int(LEGENDRE);
  bases["bspline"] = int(BSPLINE);
  module.attr("JOINT_KINDS") = joints;
  module.attr("BOUND_KINDS") = bounds;
  module.attr("BASIS_KINDS") = bases;
  py::class_<Kernel>(module, "Kernel")
      .def(py::init<const std::vector<int>&, const Matrix&, const std::vector<int>&, const std::vector<Matrix>&,
                    const Vector&, const Matrix&, const std::vector<Matrix>&, const Vector&, const Vector&,
                    const IndexVector&, const IndexVector&, const IndexVector&, const IndexVector&,
                    const IndexVector&>())
      .def("integrate", &Kernel::integrate)
      .def("resimulate", &Kernel::resimulate)
      .def("derivative", &Kernel::derivative);
}
