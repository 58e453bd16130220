# One gtest binary for unit, scene-file, image and render tests; CLI tests drive the executables.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hart_tests
  unit/atomic_file_test.cpp
  unit/auto_bounds_test.cpp
  unit/bench_compare_test.cpp
  unit/bench_report_test.cpp
  unit/bench_resume_settings_test.cpp
  unit/bench_results_test.cpp
  unit/bvh_builder_test.cpp
  unit/bvh_traversal_test.cpp
  unit/color_legend_test.cpp
  unit/camera_test.cpp
  unit/camera_view_test.cpp
  unit/command_line_test.cpp
  unit/csg_test.cpp
  unit/cost_summary_test.cpp
  unit/demo_controls_test.cpp
  unit/distance_probe_test.cpp
  unit/frame_statistics_test.cpp
  unit/image_diff_test.cpp
  unit/json_document_test.cpp
  unit/object_bounds_test.cpp
  unit/object_layout_test.cpp
  unit/option_table_test.cpp
  unit/ray_cull_test.cpp
  unit/render_shots_test.cpp
  unit/render_test.cpp
  unit/scene_json_test.cpp
  unit/scenegen_test.cpp
  unit/storage_chunks_test.cpp
  unit/suggest_test.cpp
  unit/tile_bands_test.cpp
  unit/trace_path_test.cpp
)
target_link_libraries(hart_tests PRIVATE hart_cli hart_demo_headless hart_scenegen hart_image_diff GTest::gtest_main hart_warnings)
target_compile_definitions(hart_tests PRIVATE
  HART_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HART_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
hart_precompile_headers(hart_tests <gtest/gtest.h>)

# Validation layers on for every test; any validation message fails the test (gpu_context.cpp).
set(HART_TEST_ENV "HART_VALIDATION=1" "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime"
    "MPLCONFIGDIR=${CMAKE_BINARY_DIR}/test-output/matplotlib") # hart bench's plots: matplotlib's cache, not in $HOME
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
# The Vulkan loader rejects an XDG_RUNTIME_DIR that others can read.
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
gtest_discover_tests(hart_tests PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# A python3 that imports matplotlib, for the report tests and hart bench's plots (tests/bench/):
# Debian's python3-matplotlib lives in /usr/bin/python3, which another python3 earlier on PATH
# (pyenv, a venv) may hide.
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
  message(WARNING "No python3 imports matplotlib: report.* and bench.output.plots will fail. Run tools/install-deps.sh "
                  "or set -DHART_REPORT_PYTHON=/path/to/python3.")
  set(hart_report_python python3)
endif()

# Each face's tests in a folder of its own: cli/ (hart render, hart-scenegen, goldens), bench/
# (hart bench and its tools), demo/ (hart-demo under Xvfb); unit/ is the gtest binary above.
include(cli/cli_tests.cmake)
include(cli/golden_tests.cmake)
include(cli/csg_tests.cmake)
include(cli/scenegen_cli_tests.cmake)
include(bench/bench_tests.cmake)
include(demo/demo_tests.cmake)

# The layering: no file includes a header of a layer above its own (the check, and the check's own test).
add_test(NAME layering.includes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/layering_check.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering.self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/layering_check.py --self-test)

# tools/bench_report.py: plots and report.md from a fixed results file (tests/data/bench_report/),
# the plots alone as hart bench asks for them, a one-line failure that writes nothing on
# malformed ones, and page-sized plots of a run too big for one page. All run on copies in the build tree.
foreach(test IN ITEMS plots_from_fixed_results plots_only malformed_input_fails page_sized_plots)
  add_test(NAME report.${test}
    COMMAND "${hart_report_python}" ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_report_test.py ${test}
      --script ${PROJECT_SOURCE_DIR}/tools/bench_report.py --data ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_report
      --work ${CMAKE_CURRENT_BINARY_DIR}/report_out/${test})
  set_tests_properties(report.${test} PROPERTIES TIMEOUT 120
    ENVIRONMENT "MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/report_out/matplotlib")
endforeach()
