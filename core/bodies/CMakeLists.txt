# flotsam_bodies: rigid-body shapes, their boundary particles, their motion and moorings.
# flotsam_mesh: closed triangle meshes from STL files (3D hulls): reader,
# mass properties, point queries, boundary particles. Its own library so the
# STL fuzz target gets coverage feedback from it alone (CMakeLists.txt).
add_library(flotsam_mesh STATIC
  stl_mesh.cpp
  mesh_mass_properties.cpp
  mesh_query.cpp
  lattice_shell.cpp
  mesh_particles.cpp
)
target_include_directories(flotsam_mesh PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_mesh PUBLIC OpenMP::OpenMP_CXX PRIVATE flotsam_warnings)

add_library(flotsam_bodies STATIC
  body_shape.cpp
  body_shape_3d.cpp
  round_layers.cpp
  body_motion.cpp
  body_motion_3d.cpp
  power_take_off.cpp
  hinge_joint.cpp
  paddle_motion_3d.cpp
  prescribed_motion.cpp
  orientation_3d.cpp
  mass_properties_3d.cpp
  rigid_motion_3d.cpp
)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_include_directories(flotsam_bodies PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_bodies PUBLIC flotsam_mesh flotsam_sph flotsam_scene flotsam_waves OpenMP::OpenMP_CXX Eigen3::Eigen PRIVATE flotsam_warnings)
