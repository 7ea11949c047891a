# flotsam_scene: case-file loading, validation, --set overrides, save round trip.
find_package(tomlplusplus REQUIRED)  # test_numerics strips keys from the committed cases

flotsam_add_test(scene_tests
  SOURCES
    scene_compare.cpp
    test_defaults.cpp
    test_parse.cpp
    test_errors.cpp
    test_overrides.cpp
    test_round_trip.cpp
    test_nearest_key.cpp
    test_text_format.cpp
    test_three_d.cpp
    test_numerics.cpp
  LIBS flotsam_scene tomlplusplus::tomlplusplus)
