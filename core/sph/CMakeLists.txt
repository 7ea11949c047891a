# flotsam_sph: kernels, neighbour grid, fluid equations, boundaries, integrators.
add_library(flotsam_sph STATIC
  neighbour_grid.cpp
  fluid_forces.cpp
  fluid_forces_2d.cpp
  fluid_forces_3d.cpp
  integrators.cpp
  lind_2012_shifting.cpp
  sun_2017_shifting.cpp
  antuono_2010.cpp
  adami_2012_boundary_pressure.cpp
)
target_include_directories(flotsam_sph PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_sph PUBLIC OpenMP::OpenMP_CXX PRIVATE flotsam_warnings)
# sqrt without errno, and no floating-point traps assumed, so that the pair
# loops if-convert and vectorise (neither changes a result: they only let
# the compiler compute both arms of a select). No contraction into fused
# multiply-adds: the SSE2, AVX2 and AVX-512 clones of the interaction then
# give the same bits, the same as the scalar loop (measured: no slower).
target_compile_options(flotsam_sph PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
# The interaction's pair loop in float for scenes with the artificial
# viscosity and no background pressure (16 lanes per AVX-512 vector: 1.25x
# the double loop's speed for a whole dam-break step; see fluid_forces.cpp
# for why not the others), or always in double (the scalar loop's bits).
option(FLOTSAM_FLOAT_PAIRS "Compute the SPH pair terms in float where they keep the validations" ON)
if(FLOTSAM_FLOAT_PAIRS)
  target_compile_definitions(flotsam_sph PRIVATE FLOTSAM_FLOAT_PAIRS=1)
endif()
