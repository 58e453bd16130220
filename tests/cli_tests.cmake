# CLI refusals: `hart render` on every bad scene must fail with one line naming the problem and
# write nothing. The expected messages live in scenes/bad/expected_errors.txt, shared with
# scene_json_test.cpp; a bad scene without a line there gets a test that fails and says so.
set(HART_BAD_SCENES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad)
set(HART_EXPECTED_ERRORS ${HART_BAD_SCENES_DIR}/expected_errors.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HART_EXPECTED_ERRORS})

file(STRINGS ${HART_EXPECTED_ERRORS} hart_expected_lines REGEX "^[^#]")
file(GLOB hart_bad_scenes CONFIGURE_DEPENDS ${HART_BAD_SCENES_DIR}/*.json)

# Adds test cli.NAME: hart render SCENE must fail with a stderr line containing EXPECTED.
# Optional further arguments: EXTRA_ARGS (a|b|c, more flags for hart render), STATUS (expected exit).
function(hart_add_cli_error_test name scene expected)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "EXTRA_ARGS;STATUS" "")
  if(NOT arg_STATUS)
    set(arg_STATUS 1)
  endif()
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND}
      -DHART=$<TARGET_FILE:hart>
      "-DSCENE=${scene}"
      "-DEXPECTED=${expected}"
      "-DEXTRA_ARGS=${arg_EXTRA_ARGS}"
      -DEXPECTED_STATUS=${arg_STATUS}
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/${name}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_cli_error.cmake)
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)
endfunction()

foreach(scene IN LISTS hart_bad_scenes)
  get_filename_component(file_name ${scene} NAME)
  get_filename_component(stem ${scene} NAME_WE)
  set(expected "")
  foreach(line IN LISTS hart_expected_lines)
    string(FIND "${line}" "${file_name} " at)
    if(at EQUAL 0)
      string(LENGTH "${file_name} " skip)
      string(SUBSTRING "${line}" ${skip} -1 expected)
      string(REGEX REPLACE "\\.\\.\\.$" "" expected "${expected}") # "..." marks a prefix
    endif()
  endforeach()
  hart_add_cli_error_test(bad_scene.${stem} ${scene} "${expected}")
endforeach()

hart_add_cli_error_test(missing_scene_file ${CMAKE_CURRENT_BINARY_DIR}/cli_out/no_such_scene.json
  "no_such_scene.json: cannot read file: No such file or directory")

# Flags and devices a user can get wrong, on a valid scene.
set(good_scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/minimal.json)
hart_add_cli_error_test(width_zero ${good_scene} "--width: Value 0 not in range" EXTRA_ARGS "--width|0" STATUS 2)
hart_add_cli_error_test(height_too_large ${good_scene} "--height: Value 16385 not in range" EXTRA_ARGS "--height|16385" STATUS 2)
hart_add_cli_error_test(unknown_shading ${good_scene} "--shading: blob not in" EXTRA_ARGS "--shading|blob" STATUS 2)
hart_add_cli_error_test(unknown_flag ${good_scene} "--colour" EXTRA_ARGS "--colour|red" STATUS 2)
hart_add_cli_error_test(unknown_camera ${good_scene} "--camera nosuch: " EXTRA_ARGS "--camera|nosuch")
hart_add_cli_error_test(device_index_out_of_range ${good_scene} "--device 99: no device with that index" EXTRA_ARGS "--device|99")
hart_add_cli_error_test(device_name_unknown ${good_scene} "--device no-such-gpu: no device name contains it" EXTRA_ARGS "--device|no-such-gpu")
# Out of device memory at each allocation a render makes (objects, BVH nodes, cost buffers, colour
# target, readback): one line naming what was being allocated, exit 1, no output file.
foreach(n RANGE 1 6)
  hart_add_cli_error_test(out_of_device_memory_at_allocation_${n} ${good_scene} "out of device memory allocating ")
  set_property(TEST cli.out_of_device_memory_at_allocation_${n} APPEND PROPERTY ENVIRONMENT "HART_FAIL_DEVICE_ALLOCATION=${n}")
endforeach()
# No Vulkan driver at all: one line saying what to install, not a crash.
hart_add_cli_error_test(no_vulkan_driver ${good_scene} "no Vulkan" )
set_property(TEST cli.no_vulkan_driver APPEND PROPERTY ENVIRONMENT "VK_DRIVER_FILES=/nonexistent/icd.json" "VK_ICD_FILENAMES=/nonexistent/icd.json")
