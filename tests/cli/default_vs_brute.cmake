# cmake -P driver: a random scene rendered with no acceleration flags (--accel auto) must show the
# same geometry as brute force (--accel paper): lit images within hart-imgdiff's default
# tolerance, hit counts within MAX_HIT_DELTA pixels, and --stats saying what --accel chose.
#   cmake -DHART=<hart> -DSCENEGEN=<hart-scenegen> -DIMGDIFF=<hart-imgdiff> -DOUT_DIR=<dir>
#         -DSCENEGEN_ARGS=a|b -DSIZE=N -DMAX_HIT_DELTA=N -P default_vs_brute.cmake
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/abs_difference.cmake)
hart_require_defines(HART SCENEGEN IMGDIFF OUT_DIR SCENEGEN_ARGS SIZE MAX_HIT_DELTA)
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "|" ";" scenegen_args "${SCENEGEN_ARGS}")
execute_process(COMMAND ${SCENEGEN} random ${scenegen_args} --out ${OUT_DIR}/scene.json RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart-scenegen failed (${rc}): ${err}")
endif()

foreach(side default brute)
  set(flags "")
  if(side STREQUAL "brute")
    set(flags --accel paper)
  endif()
  execute_process(COMMAND ${HART} render ${OUT_DIR}/scene.json --width ${SIZE} --height ${SIZE} --shading lit ${flags}
                          --out ${OUT_DIR}/${side}.png --stats ${OUT_DIR}/${side}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out_${side} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR err MATCHES "validation")
    message(FATAL_ERROR "hart render (${side}) failed (${rc}): ${err}")
  endif()
  file(READ ${OUT_DIR}/${side}.json stats_${side})
  string(JSON hits_${side} GET "${stats_${side}}" hit_pixels)
endforeach()

# The default chose, and said so, ray culling under a box BVH.
foreach(pair "accel=auto" "bvh=box" "bvh_traversal=ray" "accel_choice=--accel auto: bvh box, bvh-traversal ray")
  string(FIND "${pair}" "=" eq)
  string(SUBSTRING "${pair}" 0 ${eq} field)
  math(EXPR start "${eq} + 1")
  string(SUBSTRING "${pair}" ${start} -1 expected)
  string(JSON value GET "${stats_default}" ${field})
  if(NOT value STREQUAL expected)
    message(FATAL_ERROR "default render: --stats ${field} is '${value}', expected '${expected}'")
  endif()
endforeach()
if(NOT out_default MATCHES "^hart render: wrote .*default.png and .*default.json: bvh box, traversal ray, path [a-z]+ \\(--accel auto: bvh box, bvh-traversal ray\\); [0-9.]+ ms GPU\n$")
  message(FATAL_ERROR "default render: unexpected success line '${out_default}'")
endif()

hart_abs_difference(delta ${hits_default} ${hits_brute})
if(delta GREATER MAX_HIT_DELTA)
  message(FATAL_ERROR "hit pixels: default ${hits_default}, brute force ${hits_brute} (more than ${MAX_HIT_DELTA} apart)")
endif()
execute_process(COMMAND ${IMGDIFF} ${OUT_DIR}/brute.png ${OUT_DIR}/default.png --diff-out ${OUT_DIR}/diff.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE diff ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "default vs brute force: ${diff}${err} (see ${OUT_DIR}/diff.png)")
endif()
message(STATUS "default vs brute force: hits ${hits_default} / ${hits_brute}; ${diff}")
