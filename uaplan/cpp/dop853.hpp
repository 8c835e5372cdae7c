// Twin of dop853.py and of verification.py's scipy path: the dense re-simulation with scipy's
// DOP853 (adaptive steps, error estimate of orders 5 and 3, 7th-order dense output; the tableau
// is passed from uaplan/dop853.py, scipy's numbers) under the continuous control u(t) = C phi(t).
#pragma once

#include <string>

#include "common.hpp"
#include "control_system.hpp"

namespace uaplan {

struct Resimulation {
  Matrix X;             // states at the samples (K, 2n); NaN where not reached
  Vector end;           // x(T) (empty when failed)
  Matrix tau;           // torques at the samples (K, m), when asked for
  long evaluations;     // right-hand side evaluations
  std::string failure;  // empty when the horizon was reached
};

// The states (and, with torque, the torques) at the sorted sample times, within max_steps step
// attempts and max_seconds of wall-clock time.
Resimulation resimulate(ControlSystem& system, const Matrix& C, int basis_kind, const Vector& basis_params, double T,
                        const Vector& x0, double rtol, double atol, const Vector& samples, const Matrix& A,
                        const Vector& Bw, const Vector& Cn, const Vector& E3, const Vector& E5, const Matrix& D,
                        bool torque, long max_steps, double max_seconds);

}  // namespace uaplan
