// Twin of penalty.py (see penalty.hpp).
#include "penalty.hpp"

#include <algorithm>
#include <cmath>

namespace uaplan {

namespace {

double softplus(double z) { return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z))); }

double sigmoid(double z) {
  if (z >= 0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

}  // namespace

Penalty::Penalty(const std::vector<int>& kinds, const IndexVector& index, const Vector& lower, const Vector& upper,
                 double beta)
    : kinds_(kinds), index_(index), lower_(lower), upper_(upper), beta_(beta) {
  const std::size_t count = index.size();
  if (kinds.size() != count || static_cast<std::size_t>(lower.size()) != count ||
      static_cast<std::size_t>(upper.size()) != count)
    throw std::invalid_argument("the bounds' kinds, indices and limits differ in length");
  for (int kind : kinds) {
    check_code(kind, BOUND_KIND_COUNT, "bound kind");
    needs_torque_ = needs_torque_ || kind == TORQUE;
  }
}

double Penalty::rate(const Vector& x, const Vector& u, const Vector& tau, const Matrix& dtau_dx,
                     const Matrix& dtau_du, bool jacobian, Vector& grad_x, Vector& grad_u) const {
  double value = 0.0;
  if (jacobian) {
    grad_x.setZero();
    grad_u.setZero();
  }
  const Index count = static_cast<Index>(index_.size());
  for (Index p = 0; p < count; ++p) {
    const Index idx = index_[p];
    const int kind = kinds_[p];
    const double z = kind == STATE ? x[idx] : kind == CONTROL ? u[idx] : tau[idx];
    const double up = beta_ * (z - upper_[p]), lo = beta_ * (lower_[p] - z);
    value += (softplus(up) + softplus(lo)) / beta_;
    if (!jacobian) continue;
    const double dz = sigmoid(up) - sigmoid(lo);
    if (kind == STATE) {
      grad_x[idx] += dz;
    } else if (kind == CONTROL) {
      grad_u[idx] += dz;
    } else if (kind == TORQUE) {
      grad_x.noalias() += dz * dtau_dx.row(idx).transpose();
      grad_u.noalias() += dz * dtau_du.row(idx).transpose();
    }
  }
  return value;
}

}  // namespace uaplan
