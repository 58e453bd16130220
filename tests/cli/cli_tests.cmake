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
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_cli_error.cmake)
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
hart_add_cli_error_test(tiled_path_without_ray_culling ${good_scene} "--path tiled: expected --bvh-traversal ray" EXTRA_ARGS "--path|tiled|--bvh-traversal|pruned" STATUS 2)
hart_add_cli_error_test(unknown_shading ${good_scene} "--shading: expected paper, lit or steps, got blob" EXTRA_ARGS "--shading|blob" STATUS 2)
hart_add_cli_error_test(mistyped_shading ${good_scene} "--shading: expected paper, lit or steps, got lit2 (did you mean lit?)" EXTRA_ARGS "--shading|lit2" STATUS 2)
hart_add_cli_error_test(mistyped_traversal ${good_scene} "--bvh-traversal: expected paper, pruned, nearest or ray, got prunned (did you mean pruned?)" EXTRA_ARGS "--bvh-traversal|prunned" STATUS 2)
hart_add_cli_error_test(unknown_flag ${good_scene} "unknown flag --colour for render" EXTRA_ARGS "--colour|red" STATUS 2)
hart_add_cli_error_test(mistyped_flag ${good_scene} "unknown flag --shadng for render (did you mean --shading?)" EXTRA_ARGS "--shadng|lit" STATUS 2)
hart_add_cli_error_test(mistyped_flag_with_value ${good_scene} "unknown flag --widht for render (did you mean --width?)" EXTRA_ARGS "--widht=8" STATUS 2)
hart_add_cli_error_test(unknown_camera ${good_scene} "--camera nosuch: ${good_scene} has no such camera (it has: main)" EXTRA_ARGS "--camera|nosuch" STATUS 2)
hart_add_cli_error_test(mistyped_camera ${good_scene} "--camera mian: ${good_scene} has no such camera (did you mean main? it has: main)" EXTRA_ARGS "--camera|mian" STATUS 2)
hart_add_cli_error_test(legend_without_steps ${good_scene} "--legend: only --shading steps colours by a count" EXTRA_ARGS "--legend" STATUS 2)
hart_add_cli_error_test(device_index_out_of_range ${good_scene} "--device 99: no device with that index" EXTRA_ARGS "--device|99")
hart_add_cli_error_test(device_name_unknown ${good_scene} "--device no-such-gpu: no device name contains it" EXTRA_ARGS "--device|no-such-gpu")
# Out of device memory at each allocation a render makes (objects, BVH nodes, cost buffers, colour
# target, readback): one line naming what was being allocated, exit 1, no output file.
foreach(n RANGE 1 6)
  hart_add_cli_error_test(out_of_device_memory_at_allocation_${n} ${good_scene} "out of device memory allocating ")
  set_property(TEST cli.out_of_device_memory_at_allocation_${n} APPEND PROPERTY ENVIRONMENT "HART_FAIL_DEVICE_ALLOCATION=${n}")
endforeach()
# A device lost at each queue submission of a render (warm-up frame, frame, counting pass), and in
# the bound estimator's probe: one line saying the device was lost and during what, exit 1, no output.
foreach(n RANGE 1 3)
  hart_add_cli_error_test(device_lost_at_submission_${n} ${good_scene} "the Vulkan device was lost during a frame")
  set_property(TEST cli.device_lost_at_submission_${n} APPEND PROPERTY ENVIRONMENT "HART_FAIL_DEVICE_LOST=${n}")
endforeach()
hart_add_cli_error_test(device_lost_in_bound_probe ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/every_primitive.json
  "the Vulkan device was lost during a distance probe" EXTRA_ARGS "--width|64|--height|64|--bounds|sphere")
set_property(TEST cli.device_lost_in_bound_probe APPEND PROPERTY ENVIRONMENT "HART_FAIL_DEVICE_LOST=1")
# A device without subgroup ballot and vote in compute shaders: the compute paths say so and
# name the fragment path, instead of failing in pipeline creation.
foreach(path compute tiled)
  hart_add_cli_error_test(no_subgroup_ops_${path} ${good_scene} "lacks subgroup ballot and vote in compute shaders" EXTRA_ARGS "--path|${path}|--bvh-traversal|ray")
  set_property(TEST cli.no_subgroup_ops_${path} APPEND PROPERTY ENVIRONMENT "HART_FAIL_SUBGROUP_OPS=1")
endforeach()
# No Vulkan driver at all: one line saying what to install, not a crash.
hart_add_cli_error_test(no_vulkan_driver ${good_scene} "no Vulkan" )
set_property(TEST cli.no_vulkan_driver APPEND PROPERTY ENVIRONMENT "VK_DRIVER_FILES=/nonexistent/icd.json" "VK_ICD_FILENAMES=/nonexistent/icd.json")

# Limits: a statistics pass whose per-pixel cost buffer would exceed the device's
# maxStorageBufferRange is refused, naming the limit, before anything renders or is written.
hart_add_cli_error_test(stats_buffer_beyond_device_limit ${good_scene} "more than this device's maxStorageBufferRange"
  EXTRA_ARGS "--width|8192|--height|8192")
# hart-scenegen asked for a billion objects refuses the count (exit 2, as for every bad flag)
# instead of being killed for memory, and writes no file.
add_test(NAME cli.scenegen_billion_objects_refused
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart-scenegen>
    "-DARGS=random|--count|1000000000|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/billion.json"
    -DSTATUS=2 -DPREFIX=hart-scenegen: -DONE_LINE=ON "-DSTDERR=--count: expected an object count in 1 .. 2000000"
    -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/cli_out/billion.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(cli.scenegen_billion_objects_refused PROPERTIES TIMEOUT 60)

# hart render's outputs: all or nothing, never onto the scene or each other, devices and symlinks
# written through, flag values printed on one line (render_outputs.cmake lists the cases).
add_test(NAME cli.render_outputs
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENE=${good_scene}
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/render_outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_outputs.cmake)
set_tests_properties(cli.render_outputs PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
# --legend adds the steps colour bar below the image, and only when asked (goldens stay bare).
add_test(NAME cli.render_steps_legend
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENE=${good_scene}
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/render_steps_legend -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/legend_strip.cmake)
set_tests_properties(cli.render_steps_legend PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)

# Determinism: the same scene and settings give the same image bytes and counters whatever the
# driver's thread count; the Mandelbulb's numerically estimated bound and the BVH included.
function(hart_add_determinism_test name scene extra_args)
  add_test(NAME determinism.${name}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENE=${scene} "-DEXTRA_ARGS=${extra_args}"
            -DENV_A=LP_NUM_THREADS=1 -DENV_B=LP_NUM_THREADS=4
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/determinism/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/identical_renders.cmake)
  set_tests_properties(determinism.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
endfunction()
set(every_primitive ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/every_primitive.json)
hart_add_determinism_test(fragment_pruned_bvh ${every_primitive} "--width|96|--height|96|--bounds|sphere|--bvh|box|--bvh-traversal|pruned")
hart_add_determinism_test(compute_ray_culling ${every_primitive} "--width|96|--height|96|--bounds|box|--bvh|sphere|--bvh-traversal|ray|--path|compute")

# A scene larger than one storage binding renders as it does in one: objects and BVH nodes split
# over several descriptors (shaders/scene_storage.glsl) by a simulated maxStorageBufferRange give
# the same image bytes and counters on every path that reads them. A 5000-object wall: its 320 KB
# of object records, 406 KB of their data and 418 KB of BVH nodes all split at 256 KiB; the
# objects alone where ray culling runs without a BVH (every object's bound tested).
function(hart_add_storage_split_test name range split extra_args)
  add_test(NAME cli.storage_split.${name}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENEGEN=$<TARGET_FILE:hart-scenegen>
            "-DSCENEGEN_ARGS=random|--count|5000|--seed|3|--layout|wall" "-DEXTRA_ARGS=--width|64|--height|64|${extra_args}"
            -DENV_A=HART_MAX_STORAGE_BUFFER_RANGE=0 -DENV_B=HART_MAX_STORAGE_BUFFER_RANGE=${range} "-DSPLIT_IN_B=${split}"
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/storage_split/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/identical_renders.cmake)
  set_tests_properties(cli.storage_split.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
endfunction()
hart_add_storage_split_test(default 262144 "objects|bvh_nodes" "--accel|auto")
hart_add_storage_split_test(tiled_ray_objects_only 262144 "objects" "--bvh|none|--bvh-traversal|ray|--path|tiled")
hart_add_storage_split_test(fragment_pruned 262144 "objects|bvh_nodes" "--bvh|box|--bvh-traversal|pruned|--path|fragment")
hart_add_storage_split_test(fragment_ray_objects_only 262144 "objects" "--bvh|none|--bvh-traversal|ray|--path|fragment")
hart_add_storage_split_test(compute_nearest_sphere_bvh 262144 "objects|bvh_nodes" "--bvh|sphere|--bvh-traversal|nearest|--path|compute")

# --version names the commit the tree is at (taken at build time, cmake/write_git_commit.cmake).
foreach(exe hart hart-demo hart-scenegen hart-imgdiff)
  add_test(NAME cli.version_names_commit.${exe}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/version_check.cmake)
  set_tests_properties(cli.version_names_commit.${exe} PROPERTIES TIMEOUT 30)
endforeach()

# Starting an executable does not load OpenImageIO; writing an image does (app/util/image_codec.h).
add_test(NAME cli.image_codec_loads_with_the_first_image
  COMMAND ${CMAKE_COMMAND} "-DEXES=$<TARGET_FILE:hart>;$<TARGET_FILE:hart-demo>;$<TARGET_FILE:hart-scenegen>;$<TARGET_FILE:hart-imgdiff>"
          -DHART=$<TARGET_FILE:hart> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/minimal.json
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/image_codec -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/image_codec_on_demand.cmake)
set_tests_properties(cli.image_codec_loads_with_the_first_image PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)

# Fastest by default, and still right: random scenes of mixed, rotated and scaled primitives
# rendered with no flags against brute force (default_vs_brute.cmake says what is checked).
foreach(args "uniform_60|--count|60|--seed|3|--layout|uniform" "clustered_200|--count|200|--seed|5|--layout|clustered"
             "wall_400|--count|400|--seed|7|--layout|wall")
  string(REPLACE "|" ";" parts "${args}")
  list(POP_FRONT parts name)
  string(REPLACE ";" "|" scenegen_args "${parts}")
  add_test(NAME cli.default_equals_brute_force.${name}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENEGEN=$<TARGET_FILE:hart-scenegen> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/default_vs_brute/${name} "-DSCENEGEN_ARGS=${scenegen_args}" -DSIZE=160
      -DMAX_HIT_DELTA=8 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/default_vs_brute.cmake)
  set_tests_properties(cli.default_equals_brute_force.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 300)
endforeach()

# One convention for usage errors in every executable (util/command_line.h): one line naming the
# mistake, the closest known word where there is one, exit 2, and nothing written.
function(hart_add_usage_test name exe prefix args expected)
  cmake_parse_arguments(PARSE_ARGV 5 arg "" "ABSENT" "")
  add_test(NAME cli.usage.${name}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:${exe}> "-DARGS=${args}" -DSTATUS=2 "-DPREFIX=${prefix}: " -DONE_LINE=ON
            "-DSTDERR=${expected}" "-DABSENT=${arg_ABSENT}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
  set_tests_properties(cli.usage.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)
endfunction()
hart_add_usage_test(hart_unknown_command hart hart "rendr|${good_scene}" "unknown command rendr (did you mean render?): expected render or bench")
hart_add_usage_test(hart_mistyped_version hart hart "--verison" "unknown flag --verison (did you mean --version?)")
hart_add_usage_test(hart_no_command hart hart "--" "no command given: expected render or bench (try --help)")
hart_add_usage_test(hart_mistyped_bench_flag hart hart "bench|--sute|paper" "unknown flag --sute for bench (did you mean --suite?)")
hart_add_usage_test(hart_mistyped_suite hart hart "bench|--suite|papr" "--suite: expected paper, quick, scaling or csg, got papr (did you mean paper?)")
hart_add_usage_test(scenegen_unknown_command hart-scenegen hart-scenegen "randm|--count|2" "unknown command randm (did you mean random?): expected paper, random or import-lp")
hart_add_usage_test(scenegen_mistyped_layout hart-scenegen hart-scenegen "random|--count|2|--layout|wal|--out|x.json" "--layout: expected grid, uniform, clustered or wall, got wal (did you mean wall?)")
hart_add_usage_test(imgdiff_mistyped_flag hart-imgdiff hart-imgdiff "a.png|b.png|--metrc|rmse" "unknown flag --metrc (did you mean --metric?)")

# --motion moves CSG leaves: refused where it would move nothing or is not a distance, and --time
# needs it.
set(csg_scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/csg.json)
hart_add_usage_test(motion_negative hart hart "render|${csg_scene}|--motion|-1" "--motion: expected a distance >= 0 in world units, got -1")
hart_add_usage_test(motion_without_groups hart hart "render|${good_scene}|--motion|0.1"
  "--motion: moves the primitives inside CSG groups, and ${good_scene} has none (its objects stay where they are)")
hart_add_usage_test(time_without_motion hart hart "render|${csg_scene}|--time|1" "--time: only a moving scene has a time; add --motion A")
hart_add_usage_test(bench_motion_without_groups hart hart
  "bench|--scenes|${good_scene}|--motion|0.1|--frames|1|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/bench_motion_without_groups"
  "--motion: moves the primitives inside CSG groups, and scene minimal has none (its objects stay where they are)"
  ABSENT ${CMAKE_CURRENT_BINARY_DIR}/cli_out/bench_motion_without_groups)

# --csg-cells sizes the CSG pruning grids: refused out of range and where there is no grid to size.
hart_add_usage_test(csg_cells_zero hart hart "render|${csg_scene}|--csg-cells|0" "--csg-cells: Value 0 not in range 1 to 2097152")
hart_add_usage_test(csg_cells_too_many hart hart "render|${csg_scene}|--csg-cells|2097153" "--csg-cells: Value 2097153 not in range 1 to 2097152")
hart_add_usage_test(csg_cells_without_grid hart hart "render|${csg_scene}|--csg-cells|512|--csg-pruning|none"
  "--csg-cells 512: sizes the pruning grids, and there are none (--csg-pruning none)")
hart_add_usage_test(csg_cells_without_groups hart hart "render|${good_scene}|--csg-cells|512"
  "--csg-cells 512: sizes the pruning grids of CSG groups, and ${good_scene} has none")
hart_add_usage_test(bench_csg_cells_without_groups hart hart
  "bench|--scenes|${good_scene}|--csg-cells|512|--frames|1|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/bench_csg_cells_without_groups"
  "--csg-cells 512: sizes the pruning grids of CSG groups, and scene minimal has none"
  ABSENT ${CMAKE_CURRENT_BINARY_DIR}/cli_out/bench_csg_cells_without_groups)

# Help shows each fixed default and, for --configs, its keys and values.
add_test(NAME cli.help.render_shows_defaults COMMAND hart render --help)
set_tests_properties(cli.help.render_shows_defaults PROPERTIES
  PASS_REGULAR_EXPRESSION "--shading TEXT:{paper,lit,steps}=paper.*--accel TEXT:{auto,paper}=auto.*--bound-estimator TEXT:{auto,analytic,numerical}=auto.*--path TEXT:{fragment,compute,tiled,auto}=auto.*--warmup UINT:UINT in \\[0 - 1000\\]=1")
add_test(NAME cli.help.bench_shows_defaults_and_configs COMMAND hart bench --help)
set_tests_properties(cli.help.bench_shows_defaults_and_configs PROPERTIES
  PASS_REGULAR_EXPRESSION "--configs TEXT.*bounds \\(none, sphere, box, auto or scene\\), bvh \\(none, sphere or box\\), traversal \\(paper, pruned, nearest or ray\\), relaxation \\(numbers in \\[0, 1\\)\\) and path \\(fragment, compute, tiled or auto\\).*--seconds FLOAT[^=]*=2.*--min-frames UINT[^=]*=10.*--warmup UINT[^=]*=3.*--out TEXT[^=]*=bench-out")

# --stats -: the statistics on stdout alone (JSON for a pipe), the success line on stderr.
add_test(NAME cli.stats_to_stdout
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENE=${good_scene} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/stats_to_stdout
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/stats_to_stdout.cmake)
set_tests_properties(cli.stats_to_stdout PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)

# Outputs go into folders that exist: a mistyped folder is reported, not created.
set(missing_folder ${CMAKE_CURRENT_BINARY_DIR}/cli_out/no_such_folder)
hart_add_usage_test(out_folder_missing hart hart "render|${good_scene}|--out|${missing_folder}/x.png"
  "--out ${missing_folder}/x.png: no folder ${missing_folder} (create it first)" ABSENT ${missing_folder})
hart_add_usage_test(stats_folder_missing hart hart "render|${good_scene}|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/stats_folder_missing.png|--stats|${missing_folder}/x.json"
  "--stats ${missing_folder}/x.json: no folder ${missing_folder} (create it first)" ABSENT ${missing_folder})

# Sequences: --camera all writes one image per camera, --orbit N writes N numbered images, and
# --stats holds one entry per image (render_sequence.cmake).
add_test(NAME cli.render_sequences
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/link.json
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_out/render_sequences -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_sequence.cmake)
set_tests_properties(cli.render_sequences PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
hart_add_usage_test(orbit_with_every_camera hart hart "render|${good_scene}|--camera|all|--orbit|4"
  "--orbit: circles one camera; with --camera all, expected a camera name (or leave out --camera)")

# --accel auto leaves its BVH out where the scene fits one leaf (a one-object scene here), and
# says so; a BVH asked for is built all the same.
add_test(NAME cli.default_leaves_out_one_leaf_bvh
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart>
    "-DARGS=render|${good_scene}|--width|16|--height|16|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/one_leaf.png"
    "-DSTDOUT=^hart render: wrote [^ ]*one_leaf.png: bvh none, traversal ray, path fragment \\(--accel auto: bvh box, bvh-traversal ray. no BVH: 1 object fits one leaf\\)"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
add_test(NAME cli.asked_for_bvh_is_built_for_one_leaf
  COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart>
    "-DARGS=render|${good_scene}|--width|16|--height|16|--bvh|box|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_out/one_leaf_asked.png"
    "-DSTDOUT=^hart render: wrote [^ ]*one_leaf_asked.png: bvh box, traversal ray, path fragment \\(--accel auto: bvh-traversal ray\\)"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(cli.default_leaves_out_one_leaf_bvh cli.asked_for_bvh_is_built_for_one_leaf PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)
