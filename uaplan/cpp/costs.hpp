// Twin of costs.py: running integrands L(x, u, tau) integrated beside the state, with the
// gradients of their integrals from the same sensitivities.
#pragma once

#include <vector>

#include "common.hpp"

namespace uaplan {

// The cost kinds the compiled kernel integrates, exported to Python as COST_KINDS (kernel.cpp):
// x^T x (the regularizer r(x) of (11)), u^T W u and tau^T W tau (W diagonal), and 1 (the
// duration T, whose only derivative is the free horizon's, from the integrator).
enum CostKind { STATE_SQUARED = 0, CONTROL_EFFORT = 1, TORQUE_EFFORT = 2, DURATION = 3, COST_KIND_COUNT = 4 };

class Costs {
 public:
  // One entry per cost: its kind code and diagonal weights (empty: all 1; otherwise m of them).
  Costs(const std::vector<int>& kinds, const std::vector<Vector>& weights, Index control_dim);

  Index size() const { return static_cast<Index>(kinds_.size()); }
  bool needs_torque() const { return needs_torque_; }

  // Adds w L_c to value[c] for every cost at one stage (state xs, control u, torques tau) and,
  // with jacobian, w dL_c/dlambda to gradient[c]: through the state sensitivity Ss = dxs/dz and
  // du/dlambda = P(t) (control c's block of columns lead + c nf is phi(t)^T).
  void accumulate(double w, const Vector& xs, const Vector& u, const Vector& tau, const Matrix& dtau_dx,
                  const Matrix& dtau_du, bool jacobian, const Matrix& Ss, const Matrix& phi, Index row, Index lead,
                  Vector& value, std::vector<Vector>& gradient) const;

 private:
  std::vector<int> kinds_;
  std::vector<Vector> weights_;
  bool needs_torque_ = false;
};

}  // namespace uaplan
