# One gtest binary for unit, scene-file, image and render tests; CLI tests drive the executables.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hart_tests
  atomic_file_test.cpp
  auto_bounds_test.cpp
  bench_compare_test.cpp
  ${PROJECT_SOURCE_DIR}/app/bench_compare.cpp   # part of the hart CLI, not hart_core
  ${PROJECT_SOURCE_DIR}/app/bench_plan.cpp      # likewise
  ${PROJECT_SOURCE_DIR}/app/render_command.cpp  # likewise
  bvh_builder_test.cpp
  bvh_traversal_test.cpp
  camera_test.cpp
  cost_summary_test.cpp
  demo_controls_test.cpp
  distance_probe_test.cpp
  frame_statistics_test.cpp
  image_diff_test.cpp
  object_bounds_test.cpp
  ray_cull_test.cpp
  render_test.cpp
  scene_json_test.cpp
  scenegen_test.cpp
  tile_bands_test.cpp
  trace_path_test.cpp
)
target_link_libraries(hart_tests PRIVATE hart_core hart_demo_headless hart_scenegen hart_image_diff GTest::gtest_main hart_warnings)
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
include(bench_tests.cmake)
include(demo_tests.cmake)

# tools/bench_report.py: plots and report.md from a fixed results file (tests/data/bench_report/),
# and a one-line failure that writes nothing on malformed ones. Both run on copies in the build tree.
# It needs a python3 that imports matplotlib: Debian's python3-matplotlib lives in /usr/bin/python3,
# which another python3 earlier on PATH (pyenv, a venv) may hide.
find_package(Python3 COMPONENTS Interpreter)
set(HART_REPORT_PYTHON "" CACHE FILEPATH "python3 with matplotlib for the report tests (empty: search)")
set(hart_report_python "${HART_REPORT_PYTHON}")
foreach(candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
  if(NOT hart_report_python AND EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import matplotlib" RESULT_VARIABLE hart_no_matplotlib OUTPUT_QUIET ERROR_QUIET)
    if(hart_no_matplotlib EQUAL 0)
      set(hart_report_python "${candidate}")
    endif()
  endif()
endforeach()
if(NOT hart_report_python)
  message(WARNING "No python3 imports matplotlib: report.* tests will fail. Run tools/install-deps.sh "
                  "or set -DHART_REPORT_PYTHON=/path/to/python3.")
  set(hart_report_python python3)
endif()
foreach(test IN ITEMS plots_from_fixed_results malformed_input_fails)
  add_test(NAME report.${test}
    COMMAND "${hart_report_python}" ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_report.py ${test}
      --script ${PROJECT_SOURCE_DIR}/tools/bench_report.py --data ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_report
      --work ${CMAKE_CURRENT_BINARY_DIR}/report_out/${test})
  set_tests_properties(report.${test} PROPERTIES TIMEOUT 120
    ENVIRONMENT "MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/report_out/matplotlib")
endforeach()
include(scenegen_cli_tests.cmake)
