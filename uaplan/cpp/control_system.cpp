// Twin of control_system.py (see control_system.hpp).
#include "control_system.hpp"

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>

namespace uaplan {

// Pinocchio's algorithms are called on Eigen::Ref<const VectorXd>: that is the argument type
// libpinocchio_default instantiates them for, so with PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
// (setup.py) the compiler takes them from the library instead of instantiating them here; this
// file's build time falls from about four minutes to well under one.
using ConstRef = Eigen::Ref<const Eigen::VectorXd>;

struct ControlSystem::Model {
  pinocchio::Model model;
  pinocchio::Data data;
  IndexVector idx_a, idx_b, pos_in_x, vel_in_x, idx_q;
  std::vector<int> kinds;
  Vector damping_b, damping_a, q, acc, theta, v;
  // work buffers of dynamics(), sized once so that the integration loop allocates nothing
  Eigen::MatrixXd Maa, Mbb, Mba, R, sol;
  Vector rhs, ddq_b;
  Eigen::LDLT<Eigen::MatrixXd> factor;
};

ControlSystem::ControlSystem(const std::vector<int>& kinds, const Matrix& axes, const std::vector<int>& parents,
                             const std::vector<Matrix>& placements, const Vector& masses, const Matrix& levers,
                             const std::vector<Matrix>& rotational_inertias, const Vector& gravity,
                             const Vector& damping, const IndexVector& idx_a, const IndexVector& idx_b,
                             const IndexVector& pos_in_x, const IndexVector& vel_in_x, const IndexVector& idx_q)
    : model_(new Model) {
  Model& p = *model_;
  p.idx_a = idx_a;
  p.idx_b = idx_b;
  p.pos_in_x = pos_in_x;
  p.vel_in_x = vel_in_x;
  p.idx_q = idx_q;
  p.kinds = kinds;
  const std::size_t joints = kinds.size();
  for (std::size_t j = 0; j < joints; ++j) {
    const Eigen::Vector3d axis = axes.row(j).transpose();
    pinocchio::SE3 placement(Eigen::Matrix3d(placements[j].topLeftCorner<3, 3>()),
                             Eigen::Vector3d(placements[j].topRightCorner<3, 1>()));
    pinocchio::JointIndex id;
    const std::string name = "joint" + std::to_string(j + 1);
    check_code(kinds[j], JOINT_KIND_COUNT, "joint kind");
    if (kinds[j] == REVOLUTE)
      id = p.model.addJoint(parents[j], pinocchio::JointModelRevoluteUnaligned(axis), placement, name);
    else if (kinds[j] == PRISMATIC)
      id = p.model.addJoint(parents[j], pinocchio::JointModelPrismaticUnaligned(axis), placement, name);
    else if (kinds[j] == CONTINUOUS)
      id = p.model.addJoint(parents[j], pinocchio::JointModelRevoluteUnboundedUnaligned(axis), placement, name);
    else
      throw std::invalid_argument("unknown joint kind");
    p.model.appendBodyToJoint(id, pinocchio::Inertia(masses[j], levers.row(j).transpose(),
                                                     Eigen::Matrix3d(rotational_inertias[j])));
  }
  p.model.gravity.linear(gravity);
  p.data = pinocchio::Data(p.model);
  nv_ = p.model.nv;
  n_ = 2 * nv_;
  m_ = static_cast<Index>(idx_a.size());
  nb_ = static_cast<Index>(idx_b.size());
  p.damping_b.resize(nb_);
  for (Index k = 0; k < nb_; ++k) p.damping_b[k] = damping[idx_b[k]];
  p.damping_a.resize(m_);
  for (Index k = 0; k < m_; ++k) p.damping_a[k] = damping[idx_a[k]];
  tau_.resize(m_);
  dtau_dx_ = Matrix::Zero(m_, n_);
  dtau_du_ = Matrix::Zero(m_, m_);
  p.Maa.resize(m_, m_);
  p.q = Vector::Zero(p.model.nq);
  p.acc = Vector::Zero(nv_);
  p.theta.resize(nv_);
  p.v.resize(nv_);
  A_ = Matrix::Zero(n_, n_);
  for (Index k = 0; k < m_; ++k) A_(k, m_ + k) = 1.0;
  for (Index k = 0; k < nb_; ++k) A_(2 * m_ + k, 2 * m_ + nb_ + k) = 1.0;
  B_ = Matrix::Zero(n_, m_);
  for (Index k = 0; k < m_; ++k) B_(m_ + k, k) = 1.0;
  p.Mbb.resize(nb_, nb_);
  p.Mba.resize(nb_, m_);
  p.rhs.resize(nb_);
  p.ddq_b.resize(nb_);
  p.R.resize(nb_, 2 * nv_ + m_);
  p.sol.resize(nb_, 2 * nv_ + m_);
}

ControlSystem::~ControlSystem() = default;

void ControlSystem::configure(const Vector& x) {
  Model& p = *model_;
  for (Index i = 0; i < nv_; ++i) {
    p.theta[i] = x[p.pos_in_x[i]];
    p.v[i] = x[p.vel_in_x[i]];
  }
  for (std::size_t j = 0; j < p.kinds.size(); ++j) {
    const Index iq = p.idx_q[j];
    if (p.kinds[j] == CONTINUOUS) {
      p.q[iq] = std::cos(p.theta[j]);
      p.q[iq + 1] = std::sin(p.theta[j]);
    } else if (p.kinds[j] == REVOLUTE || p.kinds[j] == PRISMATIC) {
      p.q[iq] = p.theta[j];
    }
  }
}

Matrix ControlSystem::mass_matrix(const Vector& x) {
  Model& p = *model_;
  configure(x);
  pinocchio::crba(p.model, p.data, ConstRef(p.q));
  p.data.M.triangularView<Eigen::StrictlyLower>() = p.data.M.transpose().triangularView<Eigen::StrictlyLower>();
  return p.data.M;
}

Vector ControlSystem::articulated_dynamics(const Vector& x, const Vector& u) {
  Model& p = *model_;
  Vector dx(n_);
  dynamics(x, u, dx, false, true);  // tau_ of (3)
  Vector tau = Vector::Zero(nv_);
  for (Index k = 0; k < m_; ++k) tau[p.idx_a[k]] = tau_[k] - p.damping_a[k] * p.v[p.idx_a[k]];
  for (Index k = 0; k < nb_; ++k) tau[p.idx_b[k]] = -p.damping_b[k] * p.v[p.idx_b[k]];
  const Vector ddq = pinocchio::aba(p.model, p.data, ConstRef(p.q), ConstRef(p.v), ConstRef(tau));
  for (Index k = 0; k < m_; ++k) dx[m_ + k] = ddq[p.idx_a[k]];
  for (Index k = 0; k < nb_; ++k) dx[2 * m_ + nb_ + k] = ddq[p.idx_b[k]];
  return dx;
}

void ControlSystem::dynamics(const Vector& x, const Vector& u, Vector& dx, bool jacobian, bool torque) {
  Model& p = *model_;
  pinocchio::Data& data = p.data;
  const IndexVector &idx_a = p.idx_a, &idx_b = p.idx_b;
  configure(x);
  p.acc.setZero();
  for (Index k = 0; k < m_; ++k) p.acc[idx_a[k]] = u[k];
  pinocchio::crba(p.model, data, ConstRef(p.q));
  data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
  const Vector& h = pinocchio::rnea(p.model, data, ConstRef(p.q), ConstRef(p.v), ConstRef(p.acc));  // data.tau
  for (Index r = 0; r < nb_; ++r) {
    for (Index c = 0; c < nb_; ++c) p.Mbb(r, c) = data.M(idx_b[r], idx_b[c]);
    for (Index c = 0; c < m_; ++c) p.Mba(r, c) = data.M(idx_b[r], idx_a[c]);
    p.rhs[r] = h[idx_b[r]] + p.damping_b[r] * p.v[idx_b[r]];
  }
  p.factor.compute(p.Mbb);
  p.ddq_b = -p.factor.solve(p.rhs);
  const Vector& ddq_b = p.ddq_b;
  if (torque) {
    // h = M[:, a] u + N, so tau_a = h_a + M_ab ddq_b + eps_a dq_a; M_ab = M_ba^T
    for (Index k = 0; k < m_; ++k) {
      tau_[k] = h[idx_a[k]] + p.damping_a[k] * p.v[idx_a[k]];
      for (Index r = 0; r < nb_; ++r) tau_[k] += p.Mba(r, k) * ddq_b[r];
      if (jacobian)
        for (Index c = 0; c < m_; ++c) p.Maa(k, c) = data.M(idx_a[k], idx_a[c]);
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
  for (Index k = 0; k < nb_; ++k) p.acc[idx_b[k]] = ddq_b[k];
  pinocchio::computeRNEADerivatives(p.model, data, ConstRef(p.q), ConstRef(p.v), ConstRef(p.acc));
  for (Index r = 0; r < nb_; ++r) {
    for (Index c = 0; c < nv_; ++c) {
      p.R(r, c) = data.dtau_dq(idx_b[r], c);
      p.R(r, nv_ + c) = data.dtau_dv(idx_b[r], c);
    }
    p.R(r, nv_ + idx_b[r]) += p.damping_b[r];
    p.R.block(r, 2 * nv_, 1, m_) = p.Mba.row(r);
  }
  p.sol = -p.factor.solve(p.R);
  const Eigen::MatrixXd& sol = p.sol;
  for (Index r = 0; r < nb_; ++r) {
    const Index row = 2 * m_ + nb_ + r;
    for (Index c = 0; c < nv_; ++c) {
      A_(row, p.pos_in_x[c]) = sol(r, c);
      A_(row, p.vel_in_x[c]) = sol(r, nv_ + c);
    }
    for (Index c = 0; c < m_; ++c) B_(row, c) = sol(r, 2 * nv_ + c);
  }
  if (!torque) return;
  for (Index k = 0; k < m_; ++k) {
    const Index a = idx_a[k];
    for (Index c = 0; c < nv_; ++c) {
      double dq = data.dtau_dq(a, c), dv = data.dtau_dv(a, c);
      for (Index r = 0; r < nb_; ++r) {
        dq += p.Mba(r, k) * sol(r, c);
        dv += p.Mba(r, k) * sol(r, nv_ + c);
      }
      dtau_dx_(k, p.pos_in_x[c]) = dq;
      dtau_dx_(k, p.vel_in_x[c]) = dv;
    }
    dtau_dx_(k, p.vel_in_x[a]) += p.damping_a[k];
    for (Index c = 0; c < m_; ++c) {
      double du = p.Maa(k, c);
      for (Index r = 0; r < nb_; ++r) du += p.Mba(r, k) * sol(r, 2 * nv_ + c);
      dtau_du_(k, c) = du;
    }
  }
}

}  // namespace uaplan
