// Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4:389), support 2h:
//   W(q) = aD (1 - q/2)^4 (2q + 1),  q = r/h in [0, 2],
//   aD = 7 / (4 pi h^2) in 2D,  21 / (16 pi h^3) in 3D (both as in DualSPHysics, Crespo et al. 2015, Comput. Phys. Commun. 187:204).
// gradient_factor(r) = (1/r) dW/dr = -5 aD / h^2 (1 - q/2)^3 in both, so that
// grad_i W_ij = gradient_factor * r_ij.
#pragma once

#include <numbers>

#include "sph/real.hpp"

namespace flotsam {

struct WendlandC2Kernel {
  Real h = 0;           // smoothing length, m
  Real inv_h = 0;       // 1/h, 1/m
  Real alpha = 0;       // aD, 1/m^2 (2D) or 1/m^3 (3D)
  Real grad_alpha = 0;  // -5 aD / h^2, 1/m^4 (2D) or 1/m^5 (3D)

  explicit WendlandC2Kernel(Real smoothing_length, int dimension = 2)
      : h(smoothing_length), inv_h(Real(1) / smoothing_length),
        alpha(dimension == 3
                  ? Real(21) / (Real(16) * std::numbers::pi_v<Real> * smoothing_length * smoothing_length *
                                smoothing_length)
                  : Real(7) / (Real(4) * std::numbers::pi_v<Real> * smoothing_length * smoothing_length)),
        grad_alpha(Real(-5) * alpha / (smoothing_length * smoothing_length)) {}

  static constexpr Real support_factor = 2;  // support radius / h

  Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= Real(2)) return 0;
    const Real t = Real(1) - Real(0.5) * q;
    const Real t2 = t * t;
    return alpha * t2 * t2 * (Real(2) * q + Real(1));
  }
  // (1/r) dW/dr; valid for r > 0 and r < 2h (the caller has culled r >= 2h).
  // T: the arithmetic type of the caller (Real, or float in the pair loop).
  template <class T = Real>
  T gradient_factor(T r) const {
    const T t = T(1) - T(0.5) * r * static_cast<T>(inv_h);
    return static_cast<T>(grad_alpha) * t * t * t;
  }
};

}  // namespace flotsam
