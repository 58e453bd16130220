# Renders one scene under two environments, A and B, and requires byte-identical images and
# identical statistics apart from the timings: for determinism (lavapipe on 1 thread and on 4) and
# for the scene storage split over several bindings (a simulated maxStorageBufferRange).
#   cmake -DHART=<exe> (-DSCENE=<scene.json> | -DSCENEGEN=<exe> -DSCENEGEN_ARGS=a|b|c) -DOUT_DIR=<dir>
#         -DENV_A=K=V|K=V -DENV_B=K=V [-DEXTRA_ARGS=a|b|c] [-DSPLIT_IN_B=ON] -P identical_renders.cmake
# SPLIT_IN_B: B's statistics must say the objects and the BVH nodes took more than one binding each
# and A's one (storage_chunks, which is then left out of the comparison), so the check cannot pass
# without the split it is about.
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
hart_require_defines(NON_EMPTY HART OUT_DIR ENV_A ENV_B)
string(REPLACE "|" ";" extra_args "${EXTRA_ARGS}")
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
if(DEFINED SCENEGEN)
  string(REPLACE "|" ";" scenegen_args "${SCENEGEN_ARGS}")
  set(SCENE "${OUT_DIR}/scene.json")
  execute_process(COMMAND "${SCENEGEN}" ${scenegen_args} --out "${SCENE}" RESULT_VARIABLE status ERROR_VARIABLE stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hart-scenegen ${SCENEGEN_ARGS} failed (${status}):\n${stderr}")
  endif()
endif()
hart_require_defines(NON_EMPTY SCENE)

set(stats_without_timings "")
foreach(run A B)
  string(REPLACE "|" ";" env "${ENV_${run}}")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ${env}
            "${HART}" render "${SCENE}" --out "${OUT_DIR}/${run}.png" --stats "${OUT_DIR}/${run}.json" ${extra_args}
    RESULT_VARIABLE status ERROR_VARIABLE stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hart render with ${ENV_${run}} failed (${status}):\n${stderr}")
  endif()
  file(READ "${OUT_DIR}/${run}.json" stats)
  if(SPLIT_IN_B)
    foreach(storage objects bvh_nodes)
      string(JSON chunks GET "${stats}" storage_chunks ${storage})
      if(run STREQUAL "A" AND NOT chunks EQUAL 1)
        message(FATAL_ERROR "with ${ENV_A} the ${storage} took ${chunks} bindings, expected 1: ${OUT_DIR}/A.json")
      elseif(run STREQUAL "B" AND NOT chunks GREATER 1)
        message(FATAL_ERROR "with ${ENV_B} the ${storage} took ${chunks} binding, expected several: ${OUT_DIR}/B.json")
      endif()
      message(STATUS "${run}: ${storage} in ${chunks} binding(s)")
    endforeach()
    string(JSON stats REMOVE "${stats}" storage_chunks)
  endif()
  foreach(timing bounds_ms bvh_build_ms gpu_ms wall_ms auto_bounds_ms load_ms upload_ms)
    string(JSON type ERROR_VARIABLE absent TYPE "${stats}" ${timing})
    if(NOT absent)
      string(JSON stats REMOVE "${stats}" ${timing})
    endif()
  endforeach()
  list(APPEND stats_without_timings "${stats}")
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT_DIR}/A.png" "${OUT_DIR}/B.png" RESULT_VARIABLE differs)
if(differs)
  message(FATAL_ERROR "the image with ${ENV_A} differs from the image with ${ENV_B}: ${OUT_DIR}")
endif()
list(GET stats_without_timings 0 a)
list(GET stats_without_timings 1 b)
string(JSON same EQUAL "${a}" "${b}")
if(NOT same)
  message(FATAL_ERROR "the statistics with ${ENV_A} differ from those with ${ENV_B}:\n${a}\n---\n${b}")
endif()
message(STATUS "${ENV_A} and ${ENV_B}: identical image bytes and counters")
