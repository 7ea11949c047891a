// memory_use(): every array of the State is counted, a step allocates nothing
// once the first has sized the buffers, and the count scales with particles.
#include <gtest/gtest.h>

#include "sim/memory_use.hpp"
#include "sim/simulation.hpp"
#include "support/field_count.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

using test::field_count;
using test::small_tank;

TEST(MemoryUse, ListsEveryFieldOfTheState) {
  // A failure here: a field was added to State or one of its parts. Count it
  // in core/sim/memory_use.cpp, then update the number (the checkpoint guard
  // in tests/record has the same list).
  EXPECT_EQ(field_count<State>(), 16u);
  EXPECT_EQ(field_count<ParticleArrays>(), 11u);
  EXPECT_EQ(field_count<IntegratorMemory>(), 7u);
  EXPECT_EQ(field_count<FluidRates>(), 22u);
  EXPECT_EQ(field_count<NeighbourGrid>(), 9u);
}

TEST(MemoryUse, CountsAtLeastTheParticleArrays) {
  Compiled c = compile(small_tank());
  ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  const std::size_t n = c.state.particles.size();
  const MemoryUse m = memory_use(c.model, c.state);
  EXPECT_GE(m.particles, n * (6 * sizeof(Real) + sizeof(ParticleKind) + sizeof(std::uint32_t)));
  EXPECT_GE(m.integrator, n * 5 * sizeof(Real));         // symplectic: x, y, vx, vy, density at the step's start
  EXPECT_GE(m.rates, n * 3 * sizeof(Real));               // ax, ay, density rate
  EXPECT_GE(m.neighbours, n * sizeof(std::uint32_t) * 2);  // cell of each particle, sort permutation
  EXPECT_EQ(m.total(), m.particles + m.rates + m.integrator + m.neighbours + m.bodies);
}

TEST(MemoryUse, StepsAfterTheFirstAllocateNothing) {
  Compiled c = compile(small_tank());
  ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  const std::size_t after_first = memory_use(c.model, c.state).total();
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  EXPECT_EQ(memory_use(c.model, c.state).total(), after_first);
}

TEST(MemoryUse, GrowsWithTheParticleCount) {
  Scene coarse = small_tank();
  Scene fine = small_tank();
  fine.fluid.spacing = coarse.fluid.spacing / 2;
  Compiled a = compile(coarse), b = compile(fine);
  ASSERT_TRUE(step(a.model, a.state, 1.0).ok);
  ASSERT_TRUE(step(b.model, b.state, 1.0).ok);
  const double per_a = double(memory_use(a.model, a.state).total()) / double(a.state.particles.size());
  const double per_b = double(memory_use(b.model, b.state).total()) / double(b.state.particles.size());
  EXPECT_GT(b.state.particles.size(), 3 * a.state.particles.size());
  EXPECT_NEAR(per_b, per_a, 0.5 * per_a);  // per particle, not per cell or per run
}

}  // namespace
}  // namespace flotsam
