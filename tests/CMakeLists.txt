# One gtest binary for unit, scene-file, image and render tests; CLI tests drive the executables.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hart_tests
  camera_test.cpp
  distance_probe_test.cpp
  frame_statistics_test.cpp
  image_diff_test.cpp
  render_test.cpp
  scene_json_test.cpp
  scenegen_test.cpp
)
target_link_libraries(hart_tests PRIVATE hart_core hart_scenegen hart_image_diff GTest::gtest_main hart_warnings)
target_compile_definitions(hart_tests PRIVATE
  HART_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HART_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# Validation layers on for every test; any validation message fails the test (gpu_context.cpp).
set(HART_TEST_ENV "HART_VALIDATION=1" "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
# The Vulkan loader rejects an XDG_RUNTIME_DIR that others can read.
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
gtest_discover_tests(hart_tests PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
  include(cli_tests.cmake)
endif()
include(golden_tests.cmake)
