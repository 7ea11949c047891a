flotsam_add_test(sph_tests
  SOURCES kernels_test.cpp neighbour_grid_test.cpp shifting_test.cpp tait_eos_test.cpp adami_2012_boundary_pressure_test.cpp
          fourtakas_2019_test.cpp
  LIBS flotsam_sph)
