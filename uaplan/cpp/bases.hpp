// Twin of bases/: the values phi(t) of the control bases u = P(t) lambda.
#pragma once

#include "common.hpp"

namespace uaplan {

// The basis kinds, exported to Python as BASIS_KINDS (kernel.cpp).
enum BasisKind { FOURIER = 0, LEGENDRE = 1, BSPLINE = 2, BASIS_KIND_COUNT = 3 };

// phi(t) into phi (its size is the number of functions): Fourier (params: omega), Legendre on
// [0, T], cubic B-spline (params: the clamped knot vector).
void basis_values(int kind, const Vector& params, double T, double t, Vector& phi);

}  // namespace uaplan
