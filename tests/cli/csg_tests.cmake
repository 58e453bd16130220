# CSG scenes: hand-written groups (tests/scenes/good/csg.json: hard and smooth, nested, rotated,
# scaled, every operator) and LipschitzPruning's three scenes as import-lp converts them
# (tests/scenes/lp/). Each is rendered brute force (every leaf of the whole tree at every step,
# no early out, no pruning grid) and compared with its golden in tests/golden/csg/; every
# acceleration (each with the default pruning grid, and the default one with a coarse grid) is
# compared with the same golden by hart-imgdiff's default metric, its hit count within
# HART_MAX_HIT_DELTA pixels of brute force's. All in lit shading (golden_tests.cmake says why).
set(HART_CSG_CASES
  "csg" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/csg.json" "front"
  "csg" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/csg.json" "close"
  "lp_test" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/test.json" "default"
  "lp_trees" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/trees.json" "default"
  "lp_molecule" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/molecule.json" "default")
set(HART_CSG_CONFIGS
  "default" "-"
  "sphere" "--accel|paper|--bounds|sphere"
  "box" "--accel|paper|--bounds|box"
  "relaxed" "--accel|paper|--bounds|box|--relaxation|0.5"
  "ray" "--accel|paper|--bvh-traversal|ray|--path|fragment"
  "ray_compute" "--accel|paper|--bvh-traversal|ray|--path|compute"
  "ray_tiled" "--accel|paper|--bvh-traversal|ray|--path|tiled"
  "bvh_box" "--bvh|box|--bvh-traversal|pruned"
  "bvh_box_ray_tiled" "--bvh|box|--bvh-traversal|ray|--path|tiled"
  "coarse_grid" "--csg-cells|512")
set(HART_CSG_GOLDEN_SIZE 200)

while(HART_CSG_CASES)
  list(POP_FRONT HART_CSG_CASES stem scene camera)
  set(out_root ${CMAKE_BINARY_DIR}/test-output/csg)
  set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden/csg/${stem}_${camera}.png)
  get_filename_component(file_stem ${scene} NAME_WE) # the driver names its outputs by it
  set(reference_stats ${out_root}/brute/${stem}/${file_stem}_${camera}.json)
  set(configs "brute" "--accel|paper|--bounds|none|--csg-pruning|none" ${HART_CSG_CONFIGS})
  while(configs)
    list(POP_FRONT configs config flags)
    if(flags STREQUAL "-")
      set(flags "--shading|lit|--warmup|0")
    else()
      set(flags "${flags}|--shading|lit|--warmup|0")
    endif()
    set(name csg.${stem}.${camera}.${config})
    set(reference "")
    if(NOT config STREQUAL "brute")
      set(reference ${reference_stats})
    endif()
    # One folder per case and config: the driver's outputs are named by the file's stem alone.
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND}
               -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
               -DSCENE=${scene} -DCAMERA=${camera} -DSIZE=${HART_CSG_GOLDEN_SIZE}
               -DEXTRA_ARGS=${flags} -DREFERENCE_STATS=${reference} -DMAX_HIT_DELTA=${HART_MAX_HIT_DELTA}
               -DGOLDEN=${golden} -DOUT_DIR=${out_root}/${config}/${stem}
               -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_and_compare.cmake)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}")
    # Compile-bound on a cold cache, the tiled configurations most (70-150 s): a COST puts them
    # early in a fresh clone's ctest, which has no timings of its own yet.
    if(config MATCHES "tiled")
      set_tests_properties(${name} PROPERTIES COST 120)
    else()
      set_tests_properties(${name} PROPERTIES COST 40)
    endif()
    if(config STREQUAL "brute")
      set_tests_properties(${name} PROPERTIES FIXTURES_SETUP csg_brute_${stem}_${camera})
    else()
      set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED csg_brute_${stem}_${camera})
    endif()
  endwhile()
endwhile()

# A device whose one binding cannot hold the default grids (simulated: 16 MiB, where the
# molecule's 32 768-cell grid needs 35 MiB): the default comes down to 4 096 cells, says so, and
# still matches brute force's golden; a cell count asked for is refused naming the buffer.
set(small_binding "HART_MAX_STORAGE_BUFFER_RANGE=16777216")
set(molecule ${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/molecule.json)
add_test(NAME csg.lp_molecule.default.coarsened_to_fit
         COMMAND ${CMAKE_COMMAND}
           -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
           -DSCENE=${molecule} -DCAMERA=default -DSIZE=${HART_CSG_GOLDEN_SIZE}
           "-DEXTRA_ARGS=--shading|lit|--warmup|0" -DREFERENCE_STATS=${CMAKE_BINARY_DIR}/test-output/csg/brute/lp_molecule/molecule_default.json
           -DMAX_HIT_DELTA=${HART_MAX_HIT_DELTA} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/csg/lp_molecule_default.png
           -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/csg/coarsened/lp_molecule
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_and_compare.cmake)
set_tests_properties(csg.lp_molecule.default.coarsened_to_fit PROPERTIES ENVIRONMENT "${HART_TEST_ENV};${small_binding}" COST 40
                     FIXTURES_REQUIRED csg_brute_lp_molecule_default)
set(coarsened_out ${CMAKE_BINARY_DIR}/test-output/csg/coarsened/notice)
file(MAKE_DIRECTORY ${coarsened_out})
add_test(NAME csg.lp_molecule.default.coarsened_says_so
         COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart>
           "-DARGS=render|${molecule}|--width|64|--height|64|--warmup|0|--out|${coarsened_out}/m.png"
           "-DSTDERR_MATCHES=hart: the CSG pruning grids have 4096 cells each, not 32768: one binding of this device holds no more"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(csg.lp_molecule.default.coarsened_says_so PROPERTIES ENVIRONMENT "${HART_TEST_ENV};${small_binding}" COST 20)
add_test(NAME csg.lp_molecule.default.asked_cells_refused
         COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> -DSTATUS=1
           "-DARGS=render|${molecule}|--width|64|--height|64|--warmup|0|--csg-cells|32768|--out|${coarsened_out}/refused.png"
           "-DSTDERR=the CSG pruning buffer (9138942 words, grids of 32768 cells; fewer --csg-cells take less) needs 34 MiB, more than this device's maxStorageBufferRange of 16 MiB"
           -DABSENT=${coarsened_out}/refused.png
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(csg.lp_molecule.default.asked_cells_refused PROPERTIES ENVIRONMENT "${HART_TEST_ENV};${small_binding}" COST 20)

# import-lp: converting the committed copies of LipschitzPruning's files gives the committed
# imports byte for byte (so a change to the importer shows in the diff of tests/scenes/lp/), and
# each import reads back and writes out as the same text (scene_json_test checks the format's
# round trip on every good scene).
foreach(stem test trees molecule)
  add_test(NAME csg.import_lp.${stem}
    COMMAND ${CMAKE_COMMAND} -DSCENEGEN=$<TARGET_FILE:hart-scenegen>
            -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/lipschitz-pruning/${stem}.json
            -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/${stem}.json
            -DOUT=${CMAKE_BINARY_DIR}/test-output/csg/import/${stem}.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_lp_check.cmake)
  set_tests_properties(csg.import_lp.${stem} PROPERTIES TIMEOUT 60)
endforeach()

# Scenes that change every frame (--motion): every leaf moved to where it is 0.7 s into the
# motion. Brute force (the whole tree at every step, no bound, no grid, the same moved leaves)
# is the reference; the default acceleration and the tiled BVH path, whose bounds and grids were
# built once for the motion's reach and not again, must match it as the still scenes match their
# goldens. And the motion must move something: the moved brute force differs from the still golden.
set(HART_MOTION_CASES
  "lp_trees" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/trees.json" "default"
  "csg" "${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/csg.json" "front")
set(HART_MOTION_FLAGS "--motion|0.1|--time|0.7|--shading|lit|--warmup|0")
while(HART_MOTION_CASES)
  list(POP_FRONT HART_MOTION_CASES stem scene camera)
  set(out_root ${CMAKE_BINARY_DIR}/test-output/csg_motion)
  get_filename_component(file_stem ${scene} NAME_WE)
  set(brute_dir ${out_root}/brute/${stem})
  string(REPLACE "|" ";" motion_flags "${HART_MOTION_FLAGS}")
  file(MAKE_DIRECTORY ${brute_dir})
  add_test(NAME csg.motion.${stem}.${camera}.brute
    COMMAND hart render ${scene} --camera ${camera} --width ${HART_CSG_GOLDEN_SIZE} --height ${HART_CSG_GOLDEN_SIZE}
            --accel paper --bounds none --csg-pruning none ${motion_flags}
            --out ${brute_dir}/${file_stem}_${camera}.png --stats ${brute_dir}/${file_stem}_${camera}.json)
  set_tests_properties(csg.motion.${stem}.${camera}.brute PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" COST 40
                       FIXTURES_SETUP csg_motion_brute_${stem}_${camera})
  set(configs
    "default" "${HART_MOTION_FLAGS}"
    "box" "--accel|paper|--bounds|box|${HART_MOTION_FLAGS}"
    "bvh_box_ray_tiled" "--bvh|box|--bvh-traversal|ray|--path|tiled|${HART_MOTION_FLAGS}")
  while(configs)
    list(POP_FRONT configs config flags)
    set(name csg.motion.${stem}.${camera}.${config})
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND}
               -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
               -DSCENE=${scene} -DCAMERA=${camera} -DSIZE=${HART_CSG_GOLDEN_SIZE}
               -DEXTRA_ARGS=${flags} -DREFERENCE_STATS=${brute_dir}/${file_stem}_${camera}.json -DMAX_HIT_DELTA=${HART_MAX_HIT_DELTA}
               -DGOLDEN=${brute_dir}/${file_stem}_${camera}.png -DOUT_DIR=${out_root}/${config}/${stem}
               -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_and_compare.cmake)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" COST 40 FIXTURES_REQUIRED csg_motion_brute_${stem}_${camera})
  endwhile()
  add_test(NAME csg.motion.${stem}.${camera}.moves
           COMMAND hart-imgdiff ${brute_dir}/${file_stem}_${camera}.png ${CMAKE_CURRENT_SOURCE_DIR}/golden/csg/${stem}_${camera}.png)
  set_tests_properties(csg.motion.${stem}.${camera}.moves PROPERTIES FIXTURES_REQUIRED csg_motion_brute_${stem}_${camera}
                       PASS_REGULAR_EXPRESSION "-> FAIL \\(bad_pixels")
endwhile()
