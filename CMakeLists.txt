# Flotsam: WCSPH + rigid bodies for floating and impacting bodies in water.
cmake_minimum_required(VERSION 3.25)
project(flotsam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Scoped options: core and its tests need none of GL, ImGui or HDF5.
option(FLOTSAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLOTSAM_BUILD_CLI "Build the flotsam command-line front end" ON)
option(FLOTSAM_BUILD_BENCH "Build the Google Benchmark microbenchmarks" OFF)
option(FLOTSAM_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(FLOTSAM_BUILD_RECORD "Build core/record: run.h5 record/replay (needs HDF5)" ON)
option(FLOTSAM_BUILD_RENDER "Build render/: the OpenGL renderer, OSMesa and PNG (needs OSMesa, libpng)" ON)
option(FLOTSAM_BUILD_STUDIO "Build flotsam-studio (ImGui + GLFW; needs render and record)" ON)
option(FLOTSAM_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/reliability.md)" OFF)
if(FLOTSAM_BUILD_STUDIO AND NOT (FLOTSAM_BUILD_RENDER AND FLOTSAM_BUILD_RECORD))
  message(WARNING "flotsam-studio needs FLOTSAM_BUILD_RENDER and FLOTSAM_BUILD_RECORD: not building it")
  set(FLOTSAM_BUILD_STUDIO OFF)
endif()

# Warnings for every target of ours (not for third-party code).
add_library(flotsam_warnings INTERFACE)
target_compile_options(flotsam_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
if(FLOTSAM_NATIVE)
  target_compile_options(flotsam_warnings INTERFACE -march=native)
endif()

if(FLOTSAM_BUILD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FLOTSAM_BUILD_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "use the fuzz or asan preset (CMakePresets.json), or set CMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(core)
if(FLOTSAM_BUILD_FUZZ)
  # Coverage feedback for libFuzzer in the code the fuzz targets exercise
  # (the case loader, the STL reader, the run.h5 reader) and nowhere else: the unit tests of
  # a shared ASan build keep their speed. The targets add -fsanitize=fuzzer.
  foreach(fuzzed IN ITEMS flotsam_scene flotsam_mesh flotsam_record)
    if(TARGET ${fuzzed})
      target_compile_options(${fuzzed} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()
if(FLOTSAM_BUILD_RENDER)
  add_subdirectory(render)
endif()
if(FLOTSAM_BUILD_CLI)
  add_subdirectory(studio)
endif()
if(FLOTSAM_BUILD_STUDIO)
  add_subdirectory(studio/gui)
endif()
if(FLOTSAM_BUILD_TESTS OR FLOTSAM_BUILD_FUZZ)
  enable_testing()
endif()
if(FLOTSAM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FLOTSAM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
