// Twin of bases/ (see bases.hpp).
#include "bases.hpp"

#include <algorithm>
#include <cmath>

namespace uaplan {

void basis_values(int kind, const Vector& params, double T, double t, Vector& phi) {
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
  } else if (kind == BSPLINE) {  // Cox-de Boor on the span of t (The NURBS Book, A2.2), degree 3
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
  } else {
    check_code(kind, BASIS_KIND_COUNT, "basis kind");  // raises
  }
}

}  // namespace uaplan
