# flotsam_sim: Scene -> Model + State, the step pipeline, time-step control.
add_library(flotsam_sim STATIC
  model.cpp
  sampling.cpp
  initial_fields.cpp
  compile.cpp
  compile_bodies.cpp
  compile_bodies_3d.cpp
  compile_ptos.cpp
  compile_hinges.cpp
  compile_waves.cpp
  paddle_absorption.cpp
  step.cpp
  divergence.cpp
  snapshot.cpp
  memory_use.cpp
  steer.cpp
)
target_include_directories(flotsam_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_sim PUBLIC flotsam_sph flotsam_bodies flotsam_waves PRIVATE flotsam_warnings)
