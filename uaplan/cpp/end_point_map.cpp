// Twin of end_point_map.py (see end_point_map.hpp).
#include "end_point_map.hpp"

#include <limits>

namespace uaplan {

Integration integrate(ControlSystem& system, const Matrix& U, const Matrix& phi, const Matrix& a, const Vector& b,
                      double h, const Vector& x0, const Penalty& penalty, const Costs& costs, bool jacobian,
                      bool state_sensitivity, double horizon_rate) {
  const Index n = system.state_dim(), m = system.control_dim(), nb = system.passive_dim();
  const Index stages = b.size();
  const Index steps = U.rows() / stages;
  const Index nf = phi.cols();
  // sensitivity columns: d/dx0 first when asked for (lead of them), then d/dlambda, then d/dT
  // with a free horizon: the stage controls are fixed in sigma = t / T, and h = T / steps
  // (times the segment's share), so every h in the scheme has the direct derivative h / T
  const Index lead = (jacobian && state_sensitivity) ? n : 0;
  const bool free_horizon = jacobian && horizon_rate != 0.0;
  const Index s = lead + m * nf + (free_horizon ? 1 : 0);
  const bool torque = penalty.needs_torque() || costs.needs_torque();
  const Matrix& A = system.A();
  const Matrix& B = system.B();
  Vector grad_u(m);
  Matrix X(steps + 1, n);
  X.setConstant(std::numeric_limits<double>::quiet_NaN());
  Vector x = x0;
  X.row(0) = x.transpose();
  Matrix S = Matrix::Zero(n, jacobian ? s : 0);
  if (lead) S.leftCols(lead).setIdentity();
  double pen = 0.0;
  Vector cost = Vector::Zero(costs.size());
  Vector dpen = Vector::Zero(jacobian ? s : 0);
  std::vector<Vector> dcost(costs.size(), Vector::Zero(jacobian ? s : 0));
  std::vector<Vector> ks(stages, Vector(n));
  std::vector<Matrix> dks(jacobian ? stages : 0, Matrix(n, s));
  Vector xs(n), dx_sum(n), grad(n), u(m);
  Matrix Ss(n, jacobian ? s : 0), dS_sum(n, jacobian ? s : 0);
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
      if (free_horizon) Ss.col(s - 1) += horizon_rate * (xs - x);  // d(h sum_j a_ij k_j)/dT, direct part
      const Index row = k * stages + i;
      u = U.row(row).transpose();
      const double w = b[i];
      system.dynamics(xs, u, ks[i], jacobian, torque && w != 0.0);
      if (jacobian) {
        Matrix& dk = dks[i];
        // A = d(x')/dx: the rows of q_a', q_a'', q_b' select velocities (or vanish); only the
        // nb rows of the passive accelerations are a product
        dk.topRows(m) = Ss.middleRows(m, m);
        dk.middleRows(m, m).setZero();
        dk.middleRows(2 * m, nb) = Ss.bottomRows(nb);
        dk.bottomRows(nb).noalias() = A.bottomRows(nb) * Ss;
        for (Index c = 0; c < m; ++c) dk.middleCols(lead + c * nf, nf).noalias() += B.col(c) * phi.row(row);
        if (w != 0.0) dS_sum += w * dk;
      }
      if (w == 0.0) continue;
      dx_sum += w * ks[i];
      costs.accumulate(w, xs, u, system.tau(), system.dtau_dx(), system.dtau_du(), jacobian, Ss, phi, row, lead,
                       cost, dcost);
      if (penalty.empty()) continue;
      pen += w * penalty.rate(xs, u, system.tau(), system.dtau_dx(), system.dtau_du(), jacobian, grad, grad_u);
      if (jacobian) {
        dpen.noalias() += w * (Ss.transpose() * grad);
        // du/dlambda = P(t): control c's block is phi(t)^T
        for (Index c = 0; c < m; ++c)
          if (grad_u[c] != 0.0) dpen.segment(lead + c * nf, nf) += (w * grad_u[c]) * phi.row(row).transpose();
      }
    }
    x += h * dx_sum;
    if (jacobian) S += h * dS_sum;
    if (free_horizon) S.col(s - 1) += (horizon_rate * h) * dx_sum;
    X.row(k + 1) = x.transpose();
    if (!x.allFinite()) {
      X.bottomRows(steps - k - 1).setConstant(std::numeric_limits<double>::quiet_NaN());
      break;
    }
  }
  Integration out{X, S, h * pen, h * cost, Vector(), Matrix()};
  if (free_horizon) {  // the integrals' own h
    dpen[s - 1] += horizon_rate * pen;
    for (Index c = 0; c < costs.size(); ++c) dcost[c][s - 1] += horizon_rate * cost[c];
  }
  if (jacobian) {
    out.dpenalty = h * dpen;
    out.dcosts.resize(costs.size(), s);
    for (Index c = 0; c < costs.size(); ++c) out.dcosts.row(c) = h * dcost[c].transpose();
  }
  return out;
}

}  // namespace uaplan
