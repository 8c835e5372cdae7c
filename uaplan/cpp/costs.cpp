// Twin of costs.py (see costs.hpp).
#include "costs.hpp"

namespace uaplan {

Costs::Costs(const std::vector<int>& kinds, const std::vector<Vector>& weights, Index control_dim)
    : kinds_(kinds), weights_(weights) {
  if (weights.size() != kinds.size()) throw std::invalid_argument("the costs' kinds and weights differ in length");
  for (std::size_t c = 0; c < kinds.size(); ++c) {
    check_code(kinds[c], COST_KIND_COUNT, "cost kind");
    needs_torque_ = needs_torque_ || kinds[c] == TORQUE_EFFORT;
    if (weights_[c].size() == 0) weights_[c] = Vector::Ones(control_dim);
    if ((kinds[c] == CONTROL_EFFORT || kinds[c] == TORQUE_EFFORT) && weights_[c].size() != control_dim)
      throw std::invalid_argument("a cost's weights must be one per active joint");
  }
}

void Costs::accumulate(double w, const Vector& xs, const Vector& u, const Vector& tau, const Matrix& dtau_dx,
                       const Matrix& dtau_du, bool jacobian, const Matrix& Ss, const Matrix& phi, Index row,
                       Index lead, Vector& value, std::vector<Vector>& gradient) const {
  const Index nf = phi.cols();
  for (std::size_t c = 0; c < kinds_.size(); ++c) {
    const Vector& W = weights_[c];
    if (kinds_[c] == STATE_SQUARED) {
      value[c] += w * xs.squaredNorm();
      if (jacobian) gradient[c].noalias() += (2.0 * w) * (Ss.transpose() * xs);
    } else if (kinds_[c] == CONTROL_EFFORT) {
      value[c] += w * u.dot(W.cwiseProduct(u));
      if (jacobian)
        for (Index k = 0; k < u.size(); ++k)
          gradient[c].segment(lead + k * nf, nf) += (2.0 * w * W[k] * u[k]) * phi.row(row).transpose();
    } else if (kinds_[c] == TORQUE_EFFORT) {
      value[c] += w * tau.dot(W.cwiseProduct(tau));
      if (jacobian) {
        const Vector g = 2.0 * W.cwiseProduct(tau);  // dL/dtau
        const Vector gx = dtau_dx.transpose() * g, gu = dtau_du.transpose() * g;
        gradient[c].noalias() += w * (Ss.transpose() * gx);
        for (Index k = 0; k < u.size(); ++k)
          gradient[c].segment(lead + k * nf, nf) += (w * gu[k]) * phi.row(row).transpose();
      }
    } else if (kinds_[c] == DURATION) {
      value[c] += w;  // no dependence on x, u or tau
    } else {
      throw std::invalid_argument("unknown cost kind");  // checked on construction
    }
  }
}

}  // namespace uaplan
