// Twin of end_point_map.py: the end-point map (7) of the regularized system (11) by an explicit
// Runge-Kutta scheme, with the exact sensitivities of the discrete map (18) and the integrals
// of the penalty (10) and the running costs.
#pragma once

#include "common.hpp"
#include "control_system.hpp"
#include "costs.hpp"
#include "penalty.hpp"

namespace uaplan {

struct Integration {
  Matrix X;           // states on the grid (steps + 1, 2n); NaN after the motion stops being finite
  Matrix S;           // d x(T) / d(x0, lambda) (2n, lead + s), when jacobian
  double penalty;     // x_pen(T)
  Vector costs;       // J_c(T), one per cost
  Vector dpenalty;    // d x_pen(T) / d(x0, lambda), when jacobian
  Matrix dcosts;      // d J_c(T) / d(x0, lambda) (costs, lead + s), when jacobian
};

// Explicit Runge-Kutta (tableau a, b; step h) over U.rows() / stages steps under the controls U
// at the stage times, phi the basis values there; see EndPointMap._integrate for the meaning.
// horizon_rate = 1 / T (T the whole horizon) adds the column d/dT of a free horizon, 0 leaves it out.
Integration integrate(ControlSystem& system, const Matrix& U, const Matrix& phi, const Matrix& a, const Vector& b,
                      double h, const Vector& x0, const Penalty& penalty, const Costs& costs, bool jacobian,
                      bool state_sensitivity, double horizon_rate = 0.0);

}  // namespace uaplan
