// Twin of control_system.py: partial feedback linearization (3)-(5) of the Pinocchio model,
// x' = f(x) + G(x) u with x = (q_a, dq_a, q_b, dq_b), its Jacobians and the torques tau of (3).
//
// The Pinocchio model is rebuilt here from its joints, placements and inertias (passed from the
// Python model), so no Pinocchio object crosses the language boundary and the module does not
// depend on the binary interface of the installed Pinocchio: only its headers are used, and only
// by control_system.cpp (the model sits behind a pointer).
#pragma once

#include <memory>
#include <vector>

#include "common.hpp"

namespace uaplan {

// The joint kinds' codes, exported to Python as JOINT_KINDS (kernel.cpp).
enum JointKind { REVOLUTE = 0, PRISMATIC = 1, CONTINUOUS = 2, JOINT_KIND_COUNT = 3 };

class ControlSystem {
 public:
  ControlSystem(const std::vector<int>& kinds, const Matrix& axes, const std::vector<int>& parents,
                const std::vector<Matrix>& placements, const Vector& masses, const Matrix& levers,
                const std::vector<Matrix>& rotational_inertias, const Vector& gravity, const Vector& damping,
                const IndexVector& idx_a, const IndexVector& idx_b, const IndexVector& pos_in_x,
                const IndexVector& vel_in_x, const IndexVector& idx_q);
  ~ControlSystem();
  ControlSystem(const ControlSystem&) = delete;
  ControlSystem& operator=(const ControlSystem&) = delete;

  // x' into dx and, when jacobian, A = d(f + G u)/dx and B = G (A(), B()).  With torque, also
  // the actuator torques tau of (3) (tau()) and, when jacobian, d tau/dx and d tau/du.
  void dynamics(const Vector& x, const Vector& u, Vector& dx, bool jacobian, bool torque = false);

  // Pinocchio's articulated-body algorithm (ABA) on the same model, fed the torques (3) that
  // dynamics() computes for (x, u) and the friction: x' again by another algorithm than the
  // CRBA, RNEA and Schur solve of dynamics(), for the kernel's self-check (kernel.py).
  Vector articulated_dynamics(const Vector& x, const Vector& u);

  // The joint-space inertia matrix M(q) at the configuration of state x (nv x nv, model order).
  Matrix mass_matrix(const Vector& x);

  Index state_dim() const { return n_; }
  Index control_dim() const { return m_; }
  Index passive_dim() const { return nb_; }
  const Matrix& A() const { return A_; }
  const Matrix& B() const { return B_; }
  const Vector& tau() const { return tau_; }
  const Matrix& dtau_dx() const { return dtau_dx_; }
  const Matrix& dtau_du() const { return dtau_du_; }

 private:
  struct Model;  // Pinocchio's model, data and work buffers (control_system.cpp)
  void configure(const Vector& x);  // the model's q and v of state x
  std::unique_ptr<Model> model_;
  Index nv_ = 0, n_ = 0, m_ = 0, nb_ = 0;
  Vector tau_;
  Matrix A_, B_, dtau_dx_, dtau_du_;
};

}  // namespace uaplan
