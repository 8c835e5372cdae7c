// Twin of penalty.py (and of the box bounds of constraints.py): the rate of the extra state
// x_pen of (10), sum over the bounds of p(z - upper) + p(lower - z) with the smooth plus
// function p(y, beta) = log(1 + exp(beta y)) / beta, and its gradient.
#pragma once

#include <vector>

#include "common.hpp"

namespace uaplan {

// The constraint kinds the compiled kernel integrates, exported to Python as BOUND_KINDS
// (kernel.cpp): a bound on a component of the state x, of the control u or of the torques tau.
enum BoundKind { STATE = 0, CONTROL = 1, TORQUE = 2, BOUND_KIND_COUNT = 3 };

class Penalty {
 public:
  // One entry per bound: its kind code, component index and limits (+-inf for none).
  Penalty(const std::vector<int>& kinds, const IndexVector& index, const Vector& lower, const Vector& upper,
          double beta);

  bool empty() const { return index_.empty(); }
  bool needs_torque() const { return needs_torque_; }

  // The rate at state x, control u and torques tau; with jacobian, its gradients with respect to
  // x and u (through tau(x, u) by d tau/dx and d tau/du) into grad_x and grad_u.
  double rate(const Vector& x, const Vector& u, const Vector& tau, const Matrix& dtau_dx, const Matrix& dtau_du,
              bool jacobian, Vector& grad_x, Vector& grad_u) const;

 private:
  std::vector<int> kinds_;
  IndexVector index_;
  Vector lower_, upper_;
  double beta_;
  bool needs_torque_ = false;
};

}  // namespace uaplan
