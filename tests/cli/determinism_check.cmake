# Determinism: renders SCENE twice, with lavapipe on 1 thread and on THREADS threads
# (LP_NUM_THREADS; the bound estimator's probes run on the same device), and requires byte-identical
# images and identical statistics apart from the timings.
#   cmake -DHART=<exe> -DSCENE=<scene.json> -DOUT_DIR=<dir> [-DTHREADS=4] [-DEXTRA_ARGS=a|b|c] -P determinism_check.cmake
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
hart_require_defines(NON_EMPTY HART SCENE OUT_DIR)
if(NOT DEFINED THREADS)
  set(THREADS 4)
endif()
string(REPLACE "|" ";" extra_args "${EXTRA_ARGS}")
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")

set(stats_without_timings "")
foreach(threads 1 ${THREADS})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=${threads}
            "${HART}" render "${SCENE}" --out "${OUT_DIR}/${threads}.png" --stats "${OUT_DIR}/${threads}.json" ${extra_args}
    RESULT_VARIABLE status ERROR_VARIABLE stderr)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hart render with LP_NUM_THREADS=${threads} failed (${status}):\n${stderr}")
  endif()
  file(READ "${OUT_DIR}/${threads}.json" stats)
  foreach(timing bounds_ms bvh_build_ms gpu_ms wall_ms auto_bounds_ms)
    string(JSON type ERROR_VARIABLE absent TYPE "${stats}" ${timing})
    if(NOT absent)
      string(JSON stats REMOVE "${stats}" ${timing})
    endif()
  endforeach()
  list(APPEND stats_without_timings "${stats}")
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT_DIR}/1.png" "${OUT_DIR}/${THREADS}.png" RESULT_VARIABLE differs)
if(differs)
  message(FATAL_ERROR "the image on 1 thread differs from the image on ${THREADS} threads: ${OUT_DIR}")
endif()
list(GET stats_without_timings 0 one)
list(GET stats_without_timings 1 many)
string(JSON same EQUAL "${one}" "${many}")
if(NOT same)
  message(FATAL_ERROR "the statistics on 1 thread differ from those on ${THREADS} threads:\n${one}\n---\n${many}")
endif()
message(STATUS "1 and ${THREADS} threads: identical image bytes and counters")
