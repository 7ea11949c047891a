// Cubic spline kernel (Monaghan & Lattanzio 1985, A&A 149:135), support 2h:
//   W = aD (1 - 1.5 q^2 + 0.75 q^3)   for 0 <= q < 1
//   W = aD 0.25 (2 - q)^3             for 1 <= q < 2,
//   aD = 10 / (7 pi h^2) in 2D,  1 / (pi h^3) in 3D.
// gradient_factor(r) = (1/r) dW/dr, so that grad_i W_ij = gradient_factor * r_ij.
#pragma once

#include <numbers>

#include "sph/real.hpp"

namespace flotsam {

struct CubicSplineKernel {
  Real h = 0;      // smoothing length, m
  Real inv_h = 0;  // 1/h, 1/m
  Real alpha = 0;  // aD, 1/m^2 (2D) or 1/m^3 (3D)

  explicit CubicSplineKernel(Real smoothing_length, int dimension = 2)
      : h(smoothing_length), inv_h(Real(1) / smoothing_length),
        alpha(dimension == 3
                  ? Real(1) / (std::numbers::pi_v<Real> * smoothing_length * smoothing_length * smoothing_length)
                  : Real(10) / (Real(7) * std::numbers::pi_v<Real> * smoothing_length * smoothing_length)) {}

  static constexpr Real support_factor = 2;  // support radius / h

  Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= Real(2)) return 0;
    if (q < Real(1)) return alpha * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    const Real t = Real(2) - q;
    return alpha * Real(0.25) * t * t * t;
  }
  // (1/r) dW/dr for 0 < r < 2h. Branch-free (both pieces computed, one
  // selected) so that pair loops vectorise.
  // T: the arithmetic type of the caller (Real, or float in the pair loop).
  template <class T = Real>
  T gradient_factor(T r) const {
    const T q = r * static_cast<T>(inv_h);
    const T a = static_cast<T>(alpha * inv_h * inv_h);
    const T inner = a * (T(-3) + T(2.25) * q);
    const T t = T(2) - q;
    const T outer = T(-0.75) * a * t * t / q;
    return q < T(1) ? inner : outer;
  }
};

}  // namespace flotsam
