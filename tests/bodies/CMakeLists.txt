flotsam_add_test(bodies_tests
  SOURCES body_shape_test.cpp body_motion_test.cpp prescribed_motion_test.cpp stl_mesh_test.cpp
          orientation_3d_test.cpp mass_properties_3d_test.cpp rigid_motion_3d_test.cpp body_shape_3d_test.cpp
          mooring_line_test.cpp power_take_off_test.cpp hinge_joint_test.cpp
          round_layers_test.cpp
  LIBS flotsam_bodies)
