# Tests of render/ (headless, through OSMesa)
flotsam_add_test(test_render
  SOURCES test_renderer.cpp test_layers.cpp test_camera.cpp test_scene_3d.cpp
  LIBS flotsam_render)
