# flotsam_session: the simulation in a worker thread (commands in, snapshots
# out) and the scene editor model. No GUI code; the studio and tests use it.
find_package(Threads REQUIRED)
add_library(flotsam_session STATIC
  session.cpp
  scene_editor.cpp
  scene_editor_3d.cpp
)
target_include_directories(flotsam_session PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(flotsam_session
  PUBLIC flotsam_sim flotsam_scene flotsam_bodies flotsam_measure Threads::Threads
  PRIVATE flotsam_warnings)
