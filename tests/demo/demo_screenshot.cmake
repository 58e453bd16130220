# cmake -P driver, run under xvfb-run: hart-demo renders a few frames and saves the last one's
# trace (--screenshot); hart render renders the same scene, camera and size; hart-imgdiff must
# find them equal within its default tolerance. Validation is on (HART_VALIDATION=1), and any
# validation message fails the demo itself; it is checked here too.
#   -DDEMO -DHART -DIMGDIFF -DSCENE -DCAMERA -DOUT_DIR, -DDEMO_ARGS=a|b -DRENDER_ARGS=a|b
include(${CMAKE_CURRENT_LIST_DIR}/../cli/require_defines.cmake)
hart_require_defines(DEMO HART IMGDIFF SCENE CAMERA OUT_DIR DEMO_ARGS RENDER_ARGS)
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
string(REPLACE "|" ";" demo_args "${DEMO_ARGS}")
string(REPLACE "|" ";" render_args "${RENDER_ARGS}")
set(reference ${OUT_DIR}/render.png)
set(screenshot ${OUT_DIR}/demo.png)

execute_process(COMMAND ${HART} render ${SCENE} --camera ${CAMERA} --out ${reference} ${render_args}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart render failed (${rc}): ${err}")
endif()

execute_process(COMMAND ${DEMO} ${SCENE} --camera ${CAMERA} --frames 3 --screenshot ${screenshot} ${demo_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
message(STATUS "hart-demo: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart-demo failed (${rc}): ${err}")
endif()
if(err MATCHES "validation")
  message(FATAL_ERROR "validation messages: ${err}")
endif()
if(NOT EXISTS ${screenshot})
  message(FATAL_ERROR "hart-demo exited 0 but wrote no ${screenshot}")
endif()

execute_process(COMMAND ${IMGDIFF} ${screenshot} ${reference} --diff-out ${OUT_DIR}/diff.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "demo vs render: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${screenshot} differs from ${reference} (diff.png beside them)")
endif()
