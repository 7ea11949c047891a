flotsam_add_test(sim_tests
  SOURCES compile_test.cpp bodies_compile_test.cpp bodies_3d_test.cpp initial_fields_test.cpp step_test.cpp determinism_test.cpp divergence_test.cpp memory_use_test.cpp steer_test.cpp paddle_absorption_test.cpp damping_3d_test.cpp moorings_3d_test.cpp paddles_3d_test.cpp
  LIBS flotsam_sim)
