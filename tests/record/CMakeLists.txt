# Tests of core/record (run.h5); HDF5 itself to make damaged files.
# test_xdmf_vtk.cpp runs xdmf_vtk_read.py with /usr/bin/python3 (VTK's XDMF
# readers, package python3-paraview; skipped, saying so, without them).
find_package(HDF5 REQUIRED COMPONENTS C)
flotsam_add_test(test_record
  SOURCES test_recorder.cpp test_checkpoint.cpp test_reader_fuzz_findings.cpp test_global_heap_check.cpp
    test_recorder_3d.cpp test_checkpoint_3d.cpp test_run_info.cpp test_xdmf_vtk.cpp
  LIBS flotsam_record ${HDF5_C_LIBRARIES})
target_include_directories(test_record SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
