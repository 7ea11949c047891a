# flotsam_record: run.h5 record/replay (HDF5, its own target: the rest of core
# builds without HDF5). Layout: docs/record-format.md.
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(flotsam_record STATIC
  run_info.cpp
  hdf5_handle.cpp
  recorder.cpp
  extendable.cpp
  checkpoint_io.cpp
  reader.cpp
  global_heap_check.cpp
  xdmf.cpp)
target_include_directories(flotsam_record PUBLIC ${PROJECT_SOURCE_DIR}/core)
# HDF5's headers as system headers: its C macros carry old-style casts
target_include_directories(flotsam_record SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(flotsam_record PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(flotsam_record
  PUBLIC flotsam_sim
  PRIVATE ${HDF5_C_LIBRARIES} flotsam_warnings)
