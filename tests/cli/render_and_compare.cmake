# cmake -P driver for one golden test: render with the CLI (validation on, so any message fails),
# check the stats file, compare with the golden through hart-imgdiff.
# Optional: -DEXTRA_ARGS=a|b (more hart render flags), -DREFERENCE_STATS=stats.json with
# -DMAX_HIT_DELTA=N (hit_pixels must be within N of the reference's), -DTOLERANCE=T (hart-imgdiff
# --tolerance for its default bad_pixels metric, instead of its default).
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/abs_difference.cmake)
hart_require_defines(HART IMGDIFF SCENE CAMERA SIZE GOLDEN OUT_DIR)
get_filename_component(stem ${SCENE} NAME_WE)
file(MAKE_DIRECTORY ${OUT_DIR})
set(image ${OUT_DIR}/${stem}_${CAMERA}.png)
set(stats ${OUT_DIR}/${stem}_${CAMERA}.json)
file(REMOVE ${image} ${stats})
string(REPLACE "|" ";" extra_args "${EXTRA_ARGS}")

execute_process(COMMAND ${HART} render ${SCENE} --camera ${CAMERA} --width ${SIZE} --height ${SIZE}
                        --out ${image} --stats ${stats} ${extra_args}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart render failed (${rc}): ${err}")
endif()
if(err MATCHES "validation")
  message(FATAL_ERROR "validation messages: ${err}")
endif()

file(READ ${stats} json)
foreach(field width height hit_pixels miss_pixels mean_steps_hit mean_steps_miss gpu_ms device driver)
  string(JSON value ERROR_VARIABLE missing GET "${json}" ${field})
  if(missing)
    message(FATAL_ERROR "${stats}: field ${field} missing")
  endif()
endforeach()
string(JSON hits GET "${json}" hit_pixels)
string(JSON misses GET "${json}" miss_pixels)
math(EXPR total "${hits} + ${misses}")
math(EXPR expected "${SIZE} * ${SIZE}")
if(NOT total EQUAL expected OR hits EQUAL 0)
  message(FATAL_ERROR "${stats}: hit_pixels ${hits} + miss_pixels ${misses} should be ${expected}, with some hits")
endif()

if(REFERENCE_STATS)
  file(READ ${REFERENCE_STATS} reference_json)
  string(JSON reference_hits GET "${reference_json}" hit_pixels)
  hart_abs_difference(delta ${hits} ${reference_hits})
  if(delta GREATER MAX_HIT_DELTA)
    message(FATAL_ERROR "hit_pixels ${hits} differs from the brute-force ${reference_hits} by ${delta} (> ${MAX_HIT_DELTA})")
  endif()
  message(STATUS "hit_pixels ${hits}, brute force ${reference_hits}")
endif()

if(NOT EXISTS ${GOLDEN})
  message(FATAL_ERROR "no golden image ${GOLDEN}; create it with: cmake --build <build> --target update-golden")
endif()
set(tolerance_args "")
if(TOLERANCE)
  set(tolerance_args --tolerance ${TOLERANCE})
endif()
execute_process(COMMAND ${IMGDIFF} ${image} ${GOLDEN} --diff-out ${OUT_DIR}/${stem}_${CAMERA}.diff.png ${tolerance_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${stem} ${CAMERA}: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${image} differs from ${GOLDEN} (diff image beside it)")
endif()
