// Rigid-body motion coupled to the fluid through boundary particles
// (Monaghan, Kos & Issa 2003; Canelas et al. 2015 for the DualSPHysics form):
// the fluid's force on a body is the sum of m_k a_k over its particles (a_k
// from the interaction, fluid neighbours only), the body moves as a rigid
// body, and its particles are placed rigidly from its position and angle.
#pragma once

#include <vector>

#include "bodies/rigid_body.hpp"
#include "sph/fluid_forces.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace flotsam {

struct BodyConstants {
  Real particle_mass = 0;          // kg per metre (every particle)
  Real spacing = 0;                // dx, m
  Real contact_stiffness = 0;      // N/m per metre per particle pair
  std::array<double, 2> gravity{0.0, -9.81};  // m/s^2
  int dimension = 2;               // 3: the bodies move by their 3D parts (body_motion_3d.cpp)
  std::array<double, 3> gravity_3d{0.0, 0.0, -9.81};  // m/s^2 (3D)
};

// The contact spring of one particle of a body of `body_mass` made of
// `particles` particles (gather_body_loads says why so): N/m per metre (2D) or N/m (3D), and N s/m.
struct ContactSpring {
  double stiffness = 0.0, damping = 0.0;
};
ContactSpring contact_spring(double body_mass, std::size_t particles, const BodyConstants& k);

// Fluid force and torque on every body from the particles' accelerations,
// mooring forces, and contact with walls and other bodies (a penalty spring
// between boundary particles closer than two spacings: one spacing of water
// is left between the surfaces). Serial sums in the
// particles' (sorted) order, so the result does not depend on thread count.
void gather_body_loads(const std::vector<BodyModel>& models, const std::vector<MooringModel>& moorings,
                       const BodyConstants& k, const ParticleArrays& particles, const FluidRates& rates,
                       const NeighbourGrid& grid, bool contact, std::vector<BodyState>& bodies);

// Symplectic scheme (as the fluid's): predictor to the half step, corrector
// to the full step; `time` is the start of the step (paddles follow their
// motion law exactly at t + dt/2 and t + dt, with their drives `paddles`:
// State::paddles; empty: the laws as compiled).
void body_predictor(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                    const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);
void body_corrector(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                    const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);
// Verlet integrator runs: one explicit step (velocity from the loads, position
// from the mean velocity).
void body_explicit_step(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                        const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);

// Position, angle and velocities of a paddle at time t: its motion law with
// the drive `drive` (steered), or with the values it was compiled with.
void paddle_state(const BodyModel& paddle, const PaddleDrive& drive, double t, BodyState& state);
void paddle_state(const BodyModel& paddle, double t, BodyState& state);
// The drive of a paddle as compiled (never steered).
PaddleDrive compiled_drive(const PaddleMotion& paddle);
// The start-up ramp r(t) = (1 - cos(pi t / ramp)) / 2 until t = ramp (1 after
// it, and without a ramp) and its rate dr/dt (1/s).
struct PaddleRamp {
  double value = 1.0, rate = 0.0;
};
PaddleRamp paddle_ramp(double ramp, double t);

// Put every body particle where its body is: x = X + R(angle) offset,
// v = V + omega x (x - X).
void place_body_particles(const std::vector<BodyModel>& models, const std::vector<BodyState>& bodies,
                          ParticleArrays& particles);

// Mooring force on its body (world frame, N/m) and its torque about the centre of mass (N).
void mooring_load(const MooringModel& line, const BodyState& body, Vec2d& force, double& torque);
// A line's tension (N/m in 2D, N in 3D) and extension e = L - L0 - slack (m;
// negative while slack) with its body where `body` has it (moorings.csv).
struct MooringReading {
  double tension = 0.0;
  double extension = 0.0;
};
MooringReading mooring_reading(const MooringModel& line, const BodyState& body, int dimension);

// A body's rigid acceleration at time t: A and alpha for fixed bodies 0; for
// paddles and prescribed laws the law's (central difference of its velocity;
// paddles with their drives `paddles`: State::paddles, empty: the laws as
// compiled); for free bodies from their last loads (as the integrator uses
// them). at(arm): the acceleration of the point at `arm` from the centre of
// mass (world frame), A + alpha z x arm - omega^2 arm. m/s^2.
struct RigidAcceleration {
  Vec2d linear{0.0, 0.0};          // A, of the centre of mass, m/s^2
  double angular = 0.0;            // alpha, rad/s^2
  double angular_velocity = 0.0;   // omega, rad/s
  Vec2d at(Vec2d arm) const {
    const double w2 = angular_velocity * angular_velocity;
    return {linear[0] - angular * arm[1] - w2 * arm[0], linear[1] + angular * arm[0] - w2 * arm[1]};
  }
};
RigidAcceleration body_acceleration(const BodyModel& model, const BodyConstants& k,
                                    const std::vector<PaddleDrive>& paddles, const BodyState& state, double t);


// 3D runs (BodyConstants::dimension 3; the functions above call these): the
// same stage on BodyModel::three_d and BodyState::three_d, the motion by
// rigid_motion_3d. Free bodies move in their dofs, fixed ones not at all,
// paddles by their law (as in 2D: at t + dt/2 and t + dt, `time` the start
// of the step, with their drives `paddles`), other prescribed ones (constant
// velocity only in 3D) at their velocity and angular velocity:
// X = X0 + V t, q = exp(omega t) q0.
void gather_body_loads_3d(const std::vector<BodyModel>& models, const std::vector<MooringModel>& moorings,
                          const BodyConstants& k, const ParticleArrays& particles, const FluidRates& rates,
                          const NeighbourGrid& grid, bool contact, std::vector<BodyState>& bodies);
// A 3D line's pull (mooring_line.hpp) on its body: the attachment at the
// world arm r = q a q* from the centre of mass, moving at V + omega x r (N)...
MooringPull<3> mooring_pull_3d(const MooringModel& line, const BodyState3D& body);
// ...and its force (N) and torque about the centre of mass, r x F (N m), world frame.
void mooring_load_3d(const MooringModel& line, const BodyState3D& body, Vec3d& force, Vec3d& torque);
void body_predictor_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                       const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);
void body_corrector_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                       const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);
void body_explicit_step_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                           const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies);
// A 3D paddle (paddle_motion_3d.cpp): where its PaddleMotion law (the 2D
// one, paddle_state, in the x-z plane) puts it at time t, with its drive from
// `paddles` (State::paddles; empty: as compiled); y is left where it is (the
// paddle spans the tank's width). A flap pitches about its hinge line along
// y by atan(X / lever). Returns false (and leaves `state` alone) for a body
// that is not a paddle.
bool follow_paddle_law_3d(const BodyModel& model, const std::vector<PaddleDrive>& paddles, double t,
                          BodyState3D& state);
// A 3D paddle's rigid acceleration at t: the central difference of its law's
// velocities (as body_acceleration in 2D), omega the state's.
RigidAcceleration3D paddle_acceleration_3d(const BodyModel& model, const std::vector<PaddleDrive>& paddles,
                                           const BodyState3D& state, double t);
// x = X + q r_b q*, v = V + omega x (x - X).
void place_body_particles_3d(const std::vector<BodyModel>& models, const std::vector<BodyState>& bodies,
                             ParticleArrays& particles);
// A 3D body's rigid acceleration at time t (as body_acceleration): 0 for
// fixed bodies, the law's for paddles (with their drives `paddles`), omega
// alone for other prescribed ones, the equations of motion for free ones.
RigidAcceleration3D body_acceleration_3d(const BodyModel& model, const BodyConstants& k,
                                         const std::vector<PaddleDrive>& paddles, const BodyState& state, double t);
// Conversions between a BodyState3D and rigid_motion_3d's state.
RigidState3D rigid_state(const BodyState3D& b);
RigidState3D rigid_start_state(const BodyState3D& b);
void set_rigid_state(const RigidState3D& r, BodyState3D& b);

// Index of the body that owns particle id `id` (ids are contiguous per body).
std::size_t body_of_particle(const std::vector<BodyModel>& models, std::uint32_t id);

}  // namespace flotsam
