// Particle shifting (sph/lind_2012_shifting, sph/sun_2017_shifting): a perfect
// lattice stays put, and a pair pushed close together is moved apart, by Sun
// et al.'s anti-clumping term more than by the plain concentration gradient
// of the same strength (Lind et al. with A = 4: the same 4 h U dt). In 3D:
// the shifts equal a brute-force -d sum_j B(W_ij) V_j grad_i W_ij (capped at
// 0.1 h), they reduce the concentration gradient of a perturbed periodic
// lattice, a perfect lattice stays put, and particles with a truncated
// support (C_i < 0.95) are not shifted.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "sph/lind_2012_shifting.hpp"
#include "sph/sun_2017_shifting.hpp"
#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"
#include "support/sort_particles.hpp"

namespace flotsam {
namespace {

constexpr int kSide = 20;
constexpr Real kDx = Real(0.05);

struct Box {
  FluidParameters prm;
  ParticleArrays p;
  NeighbourGrid grid;
};

// A periodic 1 m x 1 m square lattice moving at 1 m/s; particle `moved`
// displaced by `offset` in x. Sorted by cell.
Box lattice(std::uint32_t moved, Real offset) {
  Box b;
  b.prm.smoothing_length = 2 * kDx;
  b.prm.spacing = kDx;
  b.prm.rest_density = 1000;
  b.prm.particle_mass = 1000 * kDx * kDx;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      b.p.x.push_back((Real(i) + Real(0.5)) * kDx);
      b.p.y.push_back((Real(j) + Real(0.5)) * kDx);
    }
  const std::size_t n = b.p.x.size();
  b.p.x[moved] += offset;
  b.p.vx.assign(n, 1);
  b.p.vy.assign(n, 0);
  b.p.density.assign(n, 1000);
  b.p.pressure.assign(n, 0);
  b.p.kind.assign(n, ParticleKind::fluid);
  b.p.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) b.p.id[i] = static_cast<std::uint32_t>(i);
  EXPECT_TRUE(configure_grid(b.grid, {0, 0}, {1, 1}, 4 * kDx, {true, true}));
  test::sort_particles(b.grid, b.p);
  return b;
}

std::size_t index_of(const ParticleArrays& p, std::uint32_t id) {
  for (std::size_t i = 0; i < p.size(); ++i) if (p.id[i] == id) return i;
  return p.size();
}

using Shift = std::function<void(Box&)>;
const Real kDt = Real(1e-3);
const Shift sun = [](Box& b) { FluidRates r; sun_2017_shift(b.prm, kDt, b.p, b.grid, r); };
const Shift lind = [](Box& b) { FluidRates r; lind_2012_shift(b.prm, 4, kDt, b.p, b.grid, r); };

TEST(Shifting, PerfectLatticeStaysPut) {
  for (const Shift& shift : {sun, lind}) {
    Box b = lattice(0, 0);
    const ParticleArrays before = b.p;
    shift(b);
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      EXPECT_NEAR(b.p.x[i], before.x[i], 1e-6 * kDx);
      EXPECT_NEAR(b.p.y[i], before.y[i], 1e-6 * kDx);
    }
  }
}

// Particle 210 (row 10, column 10) pushed to 0.4 dx of its right neighbour 211.
Real pair_gap_after(const Shift& shift) {
  Box b = lattice(210, Real(0.6) * kDx);
  shift(b);
  return b.p.x[index_of(b.p, 211)] - b.p.x[index_of(b.p, 210)];
}

TEST(Shifting, CloseParticlesAreMovedApart) {
  const Real start = Real(0.4) * kDx;
  const Real gap_sun = pair_gap_after(sun), gap_lind = pair_gap_after(lind);
  EXPECT_GT(gap_lind, start);
  EXPECT_GT(gap_sun - start, Real(1.5) * (gap_lind - start));
}

// 3D: a 10 x 10 x 10 lattice at dx = 0.05 m, h = 1.5 dx (3 cells of one
// support per direction), moving at 1 m/s along (0.36, 0.48, 0.8) (so the
// speed the laws scale with needs every component), periodic in x and y and,
// when `periodic_z`, in z; each coordinate jittered by up to `jitter` dx.
constexpr int kSide3 = 10;

Box lattice_3d(KernelType kernel, bool periodic_z, double jitter, unsigned seed = 1) {
  Box b;
  b.prm.dimension = 3;
  b.prm.kernel = kernel;
  b.prm.smoothing_length = Real(1.5) * kDx;
  b.prm.spacing = kDx;
  b.prm.rest_density = 1000;
  b.prm.particle_mass = 1000 * kDx * kDx * kDx;
  b.p.dimension = 3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::uint32_t id = 0;
  for (int k = 0; k < kSide3; ++k)
    for (int j = 0; j < kSide3; ++j)
      for (int i = 0; i < kSide3; ++i)
        b.p.push((i + 0.5 + u(rng)) * kDx, (j + 0.5 + u(rng)) * kDx, (k + 0.5 + u(rng)) * kDx, 0.36, 0.48, 0.8,
                 1000, ParticleKind::fluid, id++);
  const Real side = kSide3 * kDx;
  EXPECT_TRUE(configure_grid(b.grid, 3, {0, 0, 0}, {side, side, side}, 2 * b.prm.smoothing_length,
                             {true, true, periodic_z}));
  test::sort_particles(b.grid, b.p);
  return b;
}

// Brute force over all pairs (minimum image in periodic directions): per
// particle C_i = V_i W(0) + sum_j V_j W_ij, the weighted gradient
// sum_j B(W_ij) V_j grad_i W_ij, and the plain gradient (B = 1).
struct Concentration {
  std::vector<double> c;
  std::vector<std::array<double, 3>> weighted, plain;
};

template <class Kernel, class Weight>
Concentration concentration(const Box& b, bool periodic_z, Weight weight) {
  const Kernel kernel(b.prm.smoothing_length, 3);
  const std::size_t n = b.p.size();
  const double side = kSide3 * kDx, V = b.prm.particle_mass / 1000.0, h = b.prm.smoothing_length;
  Concentration out;
  out.c.assign(n, V * kernel.value(0));
  out.weighted.assign(n, {0, 0, 0});
  out.plain.assign(n, {0, 0, 0});
  const bool periodic[3] = {true, true, periodic_z};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double r[3] = {b.p.x[i] - b.p.x[j], b.p.y[i] - b.p.y[j], b.p.z[i] - b.p.z[j]};
      for (int d = 0; d < 3; ++d)
        if (periodic[d]) r[d] -= side * std::round(r[d] / side);
      const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      if (dist >= 2 * h) continue;
      const double w = kernel.value(dist), F = kernel.gradient_factor(dist);
      out.c[i] += V * w;
      for (int d = 0; d < 3; ++d) {
        out.weighted[i][d] += weight(w) * V * F * r[d];
        out.plain[i][d] += V * F * r[d];
      }
    }
  return out;
}

double gradient_norm2(const Concentration& c) {
  double sum = 0;
  for (const auto& g : c.plain) sum += g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
  return sum;
}

// The two laws in 3D at time step dt: the shift, and the reference's d and pair weight.
struct Law {
  const char* name;
  std::function<void(Box&, FluidRates&)> shift;
  double d;                                           // m^2
  std::function<double(double w, const Box&)> weight;  // B(W)
};

constexpr Real kDt3 = Real(5e-3);

std::vector<Law> laws_3d(Real dt = kDt3) {
  const double h = Real(1.5) * kDx, U = 1;
  return {
      {"lind", [dt](Box& b, FluidRates& r) { lind_2012_shift(b.prm, 2, dt, b.p, b.grid, r); }, 2 * h * U * dt,
       [](double, const Box&) { return 1.0; }},
      {"sun", [dt](Box& b, FluidRates& r) { sun_2017_shift(b.prm, dt, b.p, b.grid, r); }, 4 * h * U * dt,
       [](double w, const Box& b) {
         const double w_dx = b.prm.kernel == KernelType::wendland
                                 ? WendlandC2Kernel(b.prm.smoothing_length, 3).value(kDx)
                                 : CubicSplineKernel(b.prm.smoothing_length, 3).value(kDx);
         return 1 + 0.2 * std::pow(w / w_dx, 4);
       }},
  };
}

template <class Weight>
Concentration concentration_for(const Box& b, bool periodic_z, Weight weight) {
  return b.prm.kernel == KernelType::wendland ? concentration<WendlandC2Kernel>(b, periodic_z, weight)
                                              : concentration<CubicSplineKernel>(b, periodic_z, weight);
}

// Each law's shift of a perturbed (0.1 dx) periodic 3D lattice equals the
// brute-force -d sum_j B V_j grad_i W_ij in all three components (capped at
// 0.1 h; none reaches the cap here, checked), positions move by it, and the
// sum over particles of |grad C|^2 falls. Fails if the z component is
// missing or wrong, the 3D kernel constants are wrong, or a periodic z image
// is missed.
TEST(Shifting3D, MatchesTheConcentrationGradientAndReducesIt) {
  for (KernelType kernel : {KernelType::wendland, KernelType::cubic})
    for (const Law& law : laws_3d()) {
      Box b = lattice_3d(kernel, /*periodic_z=*/true, 0.1);
      const Box before = b;
      const auto weight = [&](double w) { return law.weight(w, before); };
      const Concentration c0 = concentration_for(before, true, weight);
      FluidRates r;
      law.shift(b, r);
      const double cap = 0.1 * b.prm.smoothing_length;
      double largest = 0, worst = 0;
      for (std::size_t i = 0; i < b.p.size(); ++i) {
        ASSERT_GE(c0.c[i], 0.95);
        const double got[3] = {r.shift_x[i], r.shift_y[i], r.shift_z[i]};
        for (int d = 0; d < 3; ++d) {
          worst = std::max(worst, std::abs(got[d] - -law.d * c0.weighted[i][d]));
          largest = std::max(largest, std::abs(got[d]));
        }
        EXPECT_DOUBLE_EQ(b.p.x[i], before.p.x[i] + r.shift_x[i]);
        EXPECT_DOUBLE_EQ(b.p.y[i], before.p.y[i] + r.shift_y[i]);
        EXPECT_DOUBLE_EQ(b.p.z[i], before.p.z[i] + r.shift_z[i]);
      }
      EXPECT_LT(largest, 0.5 * cap) << law.name;  // the cap does not act
      EXPECT_GT(largest, 0.01 * kDx) << law.name;  // and the shifts are not negligible
      EXPECT_LE(worst, 1e-12 * largest) << law.name;
      const double g0 = gradient_norm2(c0), g1 = gradient_norm2(concentration_for(b, true, weight));
      EXPECT_LT(g1, 0.8 * g0) << law.name << " " << int(kernel);
      RecordProperty(std::string("gradient_ratio_") + law.name + "_" + std::to_string(int(kernel)),
                     std::to_string(g1 / g0));
    }
}

// A perfect periodic 3D lattice has no concentration gradient: no shift.
TEST(Shifting3D, PerfectLatticeStaysPut) {
  for (const Law& law : laws_3d()) {
    Box b = lattice_3d(KernelType::wendland, true, 0);
    const Box before = b;
    FluidRates r;
    law.shift(b, r);
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      EXPECT_NEAR(b.p.x[i], before.p.x[i], 1e-9 * kDx) << law.name;
      EXPECT_NEAR(b.p.y[i], before.p.y[i], 1e-9 * kDx) << law.name;
      EXPECT_NEAR(b.p.z[i], before.p.z[i], 1e-9 * kDx) << law.name;
    }
  }
}

// A slab, not periodic in z: particles near its top and bottom have a
// truncated support (C_i < 0.95) and are not moved at all; the others are
// shifted as the reference says. Fails if the 3D concentration misses the
// self term or its 3D constant, or the test C_i < 0.95 is skipped.
TEST(Shifting3D, NoShiftForATruncatedSupport) {
  for (const Law& law : laws_3d()) {
    Box b = lattice_3d(KernelType::wendland, /*periodic_z=*/false, 0.1);
    const Box before = b;
    const auto weight = [&](double w) { return law.weight(w, before); };
    const Concentration c0 = concentration_for(before, false, weight);
    FluidRates r;
    law.shift(b, r);
    int truncated = 0, shifted = 0;
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      if (std::abs(c0.c[i] - 0.95) < 1e-6) continue;  // too close to call
      if (c0.c[i] < 0.95) {
        ++truncated;
        EXPECT_EQ(b.p.x[i], before.p.x[i]);
        EXPECT_EQ(b.p.y[i], before.p.y[i]);
        EXPECT_EQ(b.p.z[i], before.p.z[i]);
        EXPECT_EQ(r.shift_z[i], 0.0);
      } else {
        ++shifted;
        for (int d = 0; d < 3; ++d) {
          const double got = d == 0 ? r.shift_x[i] : d == 1 ? r.shift_y[i] : r.shift_z[i];
          EXPECT_NEAR(got, -law.d * c0.weighted[i][d], 1e-12 * kDx) << law.name;
        }
      }
    }
    EXPECT_GE(truncated, 200) << law.name;  // at least the top and bottom layers
    EXPECT_GE(shifted, 400) << law.name;
  }
}

// With a time step 8 times longer, shifts whose reference length exceeds
// 0.1 h are cut to 0.1 h along the reference direction (the 3D length, z
// included), the others are as the reference says. Fails if the cap uses
// the length in x and y only, or scales one component only.
TEST(Shifting3D, LongShiftsAreCappedAtATenthOfH) {
  for (const Law& law : laws_3d(8 * kDt3)) {
    Box b = lattice_3d(KernelType::wendland, /*periodic_z=*/true, 0.1);
    const Box before = b;
    const auto weight = [&](double w) { return law.weight(w, before); };
    const Concentration c0 = concentration_for(before, true, weight);
    FluidRates r;
    law.shift(b, r);
    const double cap = 0.1 * b.prm.smoothing_length;
    int capped = 0;
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      double want[3], len = 0;
      for (int d = 0; d < 3; ++d) {
        want[d] = -law.d * c0.weighted[i][d];
        len += want[d] * want[d];
      }
      len = std::sqrt(len);
      if (std::abs(len - cap) < 1e-9 * cap) continue;  // too close to call
      const double scale = len > cap ? cap / len : 1.0;
      capped += len > cap;
      const double got[3] = {r.shift_x[i], r.shift_y[i], r.shift_z[i]};
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(got[d], want[d] * scale, 1e-12 * cap) << law.name << " axis " << d;
    }
    EXPECT_GT(capped, 20) << law.name;
  }
}

}  // namespace
}  // namespace flotsam
