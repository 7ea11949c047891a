// Mass properties of a 3D body from its particles: a sampled box against the
// solid box's inertia, the lattice's own closed form, frames and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "bodies/mass_properties_3d.hpp"
#include "bodies/rigid_motion_3d.hpp"

namespace flotsam {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// A box a x b x c centred on `centre`, filled with particles at the centres
// of the cubic cells of side dx (counts a/dx, b/dx, c/dx: whole numbers here).
std::vector<Vector3d> sampled_box(const Vector3d& size, double dx, const Vector3d& centre) {
  std::vector<Vector3d> points;
  const int nx = static_cast<int>(std::lround(size.x() / dx)), ny = static_cast<int>(std::lround(size.y() / dx)),
            nz = static_cast<int>(std::lround(size.z() / dx));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        points.push_back(centre - 0.5 * size + dx * Vector3d(i + 0.5, j + 0.5, k + 0.5));
  return points;
}

TEST(MassProperties3D, SampledBoxAgainstTheSolidBox) {
  // Box 0.6 x 0.4 x 0.2 m at dx = 0.02 (30 x 20 x 10 particles of rho dx^3,
  // rho = 1000), centred at (1, 2, 3). On the lattice, sum over n points
  // ((i + 1/2) dx - a/2)^2 = n (a^2 - dx^2) / 12 exactly, so
  //   I_xx = M (b^2 + c^2 - 2 dx^2) / 12   (and cyclically),
  // below the solid box's M (b^2 + c^2) / 12 by the lattice discretisation
  // 2 dx^2 / (b^2 + c^2) relative (4 % for I_xx here, 0.2 % for I_zz).
  const Vector3d size(0.6, 0.4, 0.2), centre(1.0, 2.0, 3.0);
  const double dx = 0.02, rho = 1000.0;
  const std::vector<Vector3d> points = sampled_box(size, dx, centre);
  ASSERT_EQ(points.size(), 6000u);
  const MassProperties3D p = mass_properties_of_particles(points, rho * dx * dx * dx);
  const double mass = rho * size.prod();
  EXPECT_NEAR(p.mass, mass, 1e-12 * mass);
  EXPECT_NEAR((p.centre_of_mass - centre).norm(), 0.0, 1e-12);
  const double a2 = size.x() * size.x(), b2 = size.y() * size.y(), c2 = size.z() * size.z(), h2 = dx * dx;
  const Vector3d lattice(mass * (b2 + c2 - 2 * h2) / 12, mass * (a2 + c2 - 2 * h2) / 12,
                         mass * (a2 + b2 - 2 * h2) / 12);
  const Vector3d solid(mass * (b2 + c2) / 12, mass * (a2 + c2) / 12, mass * (a2 + b2) / 12);
  const Vector3d squares(b2 + c2, a2 + c2, a2 + b2);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(p.inertia(d, d), lattice[d], 1e-10 * lattice[d]) << d;
    const double relative = (solid[d] - p.inertia(d, d)) / solid[d];
    EXPECT_GT(relative, 0.0) << d;
    EXPECT_LE(relative, 2 * h2 / squares[d] * (1 + 1e-9)) << d;
  }
  // A box's axes are principal: no products of inertia.
  EXPECT_NEAR(p.inertia(0, 1), 0.0, 1e-12 * lattice.maxCoeff());
  EXPECT_NEAR(p.inertia(0, 2), 0.0, 1e-12 * lattice.maxCoeff());
  EXPECT_NEAR(p.inertia(1, 2), 0.0, 1e-12 * lattice.maxCoeff());
}

TEST(MassProperties3D, TurnedBoxHasTheTurnedTensor) {
  // The same particles turned by Q about their centre: I' = Q I Q^T, and
  // make_rigid_body_3d finds the box's axes again as the principal axes.
  const Vector3d size(0.6, 0.4, 0.2), centre(-0.5, 0.25, 1.0);
  const double dx = 0.05;
  const Quaterniond q = Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1.0, 2.0, -1.0).normalized()));
  const std::vector<Vector3d> box = sampled_box(size, dx, centre);
  std::vector<Vector3d> turned;
  for (const Vector3d& r : box) turned.push_back(centre + q * (r - centre));
  const MassProperties3D p = mass_properties_of_particles(box, 2.0);
  const MassProperties3D t = mass_properties_of_particles(turned, 2.0);
  const Matrix3d r = q.toRotationMatrix();
  EXPECT_NEAR((t.inertia - r * p.inertia * r.transpose()).norm(), 0.0, 1e-12 * p.inertia.norm());
  EXPECT_NEAR((t.centre_of_mass - centre).norm(), 0.0, 1e-12);
  const RigidBody3D body = make_rigid_body_3d(t.mass, t.inertia);
  // Moments in ascending order: I_xx (the 0.4 x 0.2 section) least, I_zz
  // (the 0.6 x 0.4 section) greatest.
  EXPECT_NEAR(body.principal_moments[0], p.inertia(0, 0), 1e-10 * p.inertia(0, 0));
  EXPECT_NEAR(body.principal_moments[2], p.inertia(2, 2), 1e-10 * p.inertia(2, 2));
  // The principal frame turned into the world: I = V diag(I_i) V^T.
  const Matrix3d v = body.principal_axes.toRotationMatrix();
  EXPECT_NEAR((v * body.principal_moments.asDiagonal() * v.transpose() - t.inertia).norm(), 0.0,
              1e-10 * t.inertia.norm());
  EXPECT_NEAR(v.determinant(), 1.0, 1e-12);
}

TEST(MassProperties3D, TwoParticlesAndRefusals) {
  // Two particles of 3 kg at +-0.5 m on y: I = diag(1.5, 0, 1.5) (2 m d^2);
  // not positive definite, so not a rigid body's inertia.
  const std::vector<Vector3d> pair{{0.0, 0.5, 1.0}, {0.0, -0.5, 1.0}};
  const MassProperties3D p = mass_properties_of_particles(pair, 3.0);
  EXPECT_NEAR((p.inertia - Vector3d(1.5, 0.0, 1.5).asDiagonal().toDenseMatrix()).norm(), 0.0, 1e-15);
  EXPECT_THROW(make_rigid_body_3d(p.mass, p.inertia), std::invalid_argument);
  EXPECT_THROW(mass_properties_of_particles({}, 1.0), std::invalid_argument);
  EXPECT_THROW(mass_properties_of_particles(pair, 0.0), std::invalid_argument);
  EXPECT_THROW(make_rigid_body_3d(0.0, Matrix3d::Identity()), std::invalid_argument);
  Matrix3d skew = Matrix3d::Identity();
  skew(0, 1) = 0.1;
  EXPECT_THROW(make_rigid_body_3d(1.0, skew), std::invalid_argument);
}

}  // namespace
}  // namespace flotsam
