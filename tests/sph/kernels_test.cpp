// Kernel properties for both kernels: normalisation, zero-sum gradients on a
// lattice, compact support, and the analytic gradient against a finite difference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {
namespace {

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<WendlandC2Kernel, CubicSplineKernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

// Integral of W over the plane by quadrature in r: 2 pi int_0^2h W(r) r dr = 1.
TYPED_TEST(KernelTest, Normalised) {
  const TypeParam k(0.013);
  const int n = 200000;
  const double dr = 2.0 * k.h / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += k.value(r) * r * dr;
  }
  EXPECT_NEAR(2.0 * std::numbers::pi * sum, 1.0, 1e-8);
}

// On a lattice of spacing dx the kernel sum approaches 1 as h/dx grows
// (Wendland C2 at h = 1.3 dx overshoots by about 1%).
TYPED_TEST(KernelTest, LatticeSumConvergesToOne) {
  const double dx = 0.01;
  auto sum_at = [&](double ratio) {
    const TypeParam k(ratio * dx);
    double sum = 0.0;
    for (int i = -8; i <= 8; ++i)
      for (int j = -8; j <= 8; ++j) sum += k.value(std::hypot(i * dx, j * dx)) * dx * dx;
    return sum;
  };
  const double coarse = std::abs(sum_at(1.3) - 1.0), fine = std::abs(sum_at(2.0) - 1.0);
  EXPECT_LT(coarse, 0.02);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 0.002);
}

// The sum of grad W over a full symmetric lattice neighbourhood is zero.
TYPED_TEST(KernelTest, GradientsSumToZero) {
  const double dx = 0.02;
  const TypeParam k(1.3 * dx);
  double gx = 0.0, gy = 0.0, gabs = 0.0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double rx = i * dx, ry = j * dx, r = std::hypot(rx, ry);
      if (r == 0.0 || r >= 2.0 * k.h) continue;
      const double f = k.gradient_factor(r);
      gx += f * rx; gy += f * ry; gabs += std::abs(f * rx) + std::abs(f * ry);
    }
  EXPECT_GT(gabs, 0.0);
  EXPECT_NEAR(gx / gabs, 0.0, 1e-12);
  EXPECT_NEAR(gy / gabs, 0.0, 1e-12);
}

// First moment: sum_j (x_j - x_i) grad W V_j = -I on a lattice (gradient of a linear field).
TYPED_TEST(KernelTest, GradientReproducesLinearField) {
  const double dx = 0.02;
  const TypeParam k(1.5 * dx);
  double mxx = 0.0, mxy = 0.0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double rx = i * dx, ry = j * dx, r = std::hypot(rx, ry);
      if (r == 0.0 || r >= 2.0 * k.h) continue;
      // grad_i W_ij = F r_ij with r_ij = x_i - x_j = -(rx, ry)
      const double f = k.gradient_factor(r);
      mxx += rx * (-f * rx) * dx * dx;
      mxy += rx * (-f * ry) * dx * dx;
    }
  EXPECT_NEAR(mxx, 1.0, 0.02);
  EXPECT_NEAR(mxy, 0.0, 1e-12);
}

TYPED_TEST(KernelTest, CompactSupport) {
  const TypeParam k(0.05);
  EXPECT_GT(k.value(0.0), 0.0);
  EXPECT_GT(k.value(1.99 * k.h), 0.0);
  EXPECT_EQ(k.value(2.0 * k.h), 0.0);
  EXPECT_EQ(k.value(3.0 * k.h), 0.0);
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  const TypeParam k(0.05);
  for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
    const double r = q * k.h, e = 1e-7 * k.h;
    const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
    EXPECT_NEAR(k.gradient_factor(r) * r, fd, 1e-6 * std::abs(fd) + 1e-9) << "q = " << q;
  }
}

TYPED_TEST(KernelTest, MonotoneDecreasing) {
  const TypeParam k(0.05);
  double last = k.value(0.0);
  for (int i = 1; i <= 100; ++i) {
    const double v = k.value(0.02 * i * k.h);
    EXPECT_LE(v, last);
    last = v;
  }
}

// 3D: the same kernels built with dimension 3 (sph/wendland_1995.hpp,
// sph/monaghan_lattanzio_1985.hpp give aD = 21 / (16 pi h^3) and 1 / (pi h^3)).

// Integral of W over space by quadrature in r: 4 pi int_0^2h W(r) r^2 dr = 1.
// Fails if the 3D normalisation constant is wrong (e.g. the 2D one kept).
// Midpoint rule on 2e5 intervals: error ~1e-11, far below the 1e-8 tolerance.
TYPED_TEST(KernelTest, Normalised3D) {
  const TypeParam k(0.013, 3);
  const int n = 200000;
  const double dr = 2.0 * k.h / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += k.value(r) * r * r * dr;
  }
  EXPECT_NEAR(4.0 * std::numbers::pi * sum, 1.0, 1e-8);
}

// The 3D sum of W dx^3 over a cubic lattice around a site approaches 1 as
// h/dx grows; fails with a wrong 3D constant (the sum would tend to another
// value) or a kernel that is not the one the constant normalises.
TYPED_TEST(KernelTest, LatticeSumConvergesToOne3D) {
  const double dx = 0.01;
  auto sum_at = [&](double ratio) {
    const TypeParam k(ratio * dx, 3);
    double sum = 0.0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j)
        for (int l = -5; l <= 5; ++l)
          sum += k.value(std::sqrt(double(i * i + j * j + l * l)) * dx) * dx * dx * dx;
    return sum;
  };
  const double coarse = std::abs(sum_at(1.3) - 1.0), fine = std::abs(sum_at(2.0) - 1.0);
  EXPECT_LT(coarse, 0.03);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 0.003);
}

// The sum of grad W over a full cubic-lattice neighbourhood is zero in each
// component (the lattice is symmetric), relative to the sum of |terms|; and
// the first moment sum_j (x_j - x_i)_a (grad_i W_ij)_b V_j (the SPH gradient
// of a linear field) is the identity to 2% (lattice error at h = 1.5 dx).
// Fails if the 3D gradient factor has the wrong scale or sign.
TYPED_TEST(KernelTest, GradientsSumToZeroAndReproduceLinearField3D) {
  const double dx = 0.02;
  const TypeParam k(1.5 * dx, 3);
  double g[3] = {0, 0, 0}, gabs = 0.0, m[3][3] = {};
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int l = -4; l <= 4; ++l) {
        const double rji[3] = {i * dx, j * dx, l * dx};  // x_j - x_i
        const double r = std::sqrt(rji[0] * rji[0] + rji[1] * rji[1] + rji[2] * rji[2]);
        if (r == 0.0 || r >= 2.0 * k.h) continue;
        const double f = k.gradient_factor(r);
        for (int a = 0; a < 3; ++a) {
          const double grad = -f * rji[a];  // grad_i W_ij = F r_ij = -F r_ji
          g[a] += grad;
          gabs += std::abs(grad);
          for (int b = 0; b < 3; ++b) m[b][a] += rji[b] * grad * dx * dx * dx;
        }
      }
  EXPECT_GT(gabs, 0.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(g[a] / gabs, 0.0, 1e-12);
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(m[a][b], a == b ? 1.0 : 0.0, a == b ? 0.02 : 1e-12);
  }
}

// The 3D gradient grad_i W = F(r) r (F = gradient_factor) against a central
// finite difference of W(|x|) along each axis at points off the axes, at
// several q on both pieces of the cubic spline. Fails if F is not (1/r) dW/dr
// of the 3D kernel (e.g. the 2D constant in the gradient only).
TYPED_TEST(KernelTest, GradientMatchesFiniteDifference3D) {
  const TypeParam k(0.05, 3);
  const double dirs[3][3] = {{0.48, -0.6, 0.64}, {-0.8, 0.36, 0.48}, {0.0, 0.6, -0.8}};  // unit vectors
  for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9})
    for (const auto& u : dirs) {
      const double x[3] = {q * k.h * u[0], q * k.h * u[1], q * k.h * u[2]};
      const double e = 1e-6 * k.h;
      const double f = k.gradient_factor(q * k.h);
      for (int a = 0; a < 3; ++a) {
        double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
        xp[a] += e;
        xm[a] -= e;
        const double fd = (k.value(std::sqrt(xp[0] * xp[0] + xp[1] * xp[1] + xp[2] * xp[2])) -
                           k.value(std::sqrt(xm[0] * xm[0] + xm[1] * xm[1] + xm[2] * xm[2]))) / (2 * e);
        const double scale = std::abs(f) * q * k.h;  // |dW/dr|
        EXPECT_NEAR(f * x[a], fd, 1e-6 * scale) << "q = " << q << ", axis " << a;
      }
    }
}

}  // namespace
}  // namespace flotsam
