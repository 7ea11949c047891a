# flotsam_bodies: rigid-body shapes, their boundary particles, their motion and moorings.
add_library(flotsam_bodies STATIC
  body_shape.cpp
  body_motion.cpp
  prescribed_motion.cpp
  orientation_3d.cpp
  mass_properties_3d.cpp
  rigid_motion_3d.cpp
)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_include_directories(flotsam_bodies PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_bodies PUBLIC flotsam_sph flotsam_scene flotsam_waves OpenMP::OpenMP_CXX Eigen3::Eigen PRIVATE flotsam_warnings)
