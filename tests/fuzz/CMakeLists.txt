# libFuzzer targets (FLOTSAM_BUILD_FUZZ, clang): the case parser, the STL
# reader and the run.h5 reader. Seed corpora in corpus/<target>/; scripts/fuzz.sh runs them
# for a bounded time (CI: scripts/test.sh); docs/reliability.md, "Fuzzing".
# Each target is also a ctest (label fuzz) that runs its seed corpus and the
# inputs of earlier findings (regressions/<target>/) once.

# flotsam_add_fuzzer(NAME SOURCES... LIBS ...)
function(flotsam_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${F_LIBS} flotsam_warnings)
  # The seeds and the inputs of earlier findings (regressions/NAME, also
  # unit tests of their own), each run once
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME ${name}.seed_corpus COMMAND ${name} -runs=0 -timeout=60 ${inputs})
  set_tests_properties(${name}.seed_corpus PROPERTIES LABELS fuzz)
endfunction()

flotsam_add_fuzzer(fuzz_case_parser
  SOURCES case_parser_fuzz.cpp
  LIBS flotsam_scene)

flotsam_add_fuzzer(fuzz_stl_reader
  SOURCES stl_reader_fuzz.cpp
  LIBS flotsam_mesh)

if(FLOTSAM_BUILD_RECORD)
  find_package(HDF5 REQUIRED COMPONENTS C)
  flotsam_add_fuzzer(fuzz_run_reader
    SOURCES run_reader_fuzz.cpp
    LIBS flotsam_record flotsam_scene ${HDF5_C_LIBRARIES})
  target_include_directories(fuzz_run_reader SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
endif()
