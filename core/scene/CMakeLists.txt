# flotsam_scene: the case description (Scene), its parameter descriptors,
# TOML load (with --set overrides and validation) and save.
find_package(tomlplusplus REQUIRED)

add_library(flotsam_scene STATIC
  case_dimension.cpp
  case_error.cpp
  case_file.cpp
  load_context.cpp
  nearest_key.cpp
  overrides.cpp
  parameters.cpp
  read_params.cpp
  read_scene.cpp
  read_value.cpp
  save_case.cpp
  scene_numerics.cpp
  text_format.cpp
  validate.cpp
)
target_include_directories(flotsam_scene PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_features(flotsam_scene PUBLIC cxx_std_20)
target_link_libraries(flotsam_scene
  PRIVATE flotsam_warnings tomlplusplus::tomlplusplus)
