# cmake -P driver, run under xvfb-run: hart-demo --orbit 3 --record flies and saves the three
# views hart render --orbit 3 renders, named alike; hart-imgdiff must find each pair equal within
# its default tolerance.
#   -DDEMO -DHART -DIMGDIFF -DSCENE -DCAMERA -DOUT_DIR
include(${CMAKE_CURRENT_LIST_DIR}/../cli/require_defines.cmake)
hart_require_defines(DEMO HART IMGDIFF SCENE CAMERA OUT_DIR)
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

execute_process(COMMAND ${HART} render ${SCENE} --camera ${CAMERA} --width 96 --height 96 --orbit 3 --out ${OUT_DIR}/render.png
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart render --orbit failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${DEMO} ${SCENE} --camera ${CAMERA} --size 96x96 --orbit 3 --record ${OUT_DIR}/demo.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
message(STATUS "hart-demo: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hart-demo --orbit --record failed (${rc}): ${err}")
endif()
if(EXISTS ${OUT_DIR}/demo_0003.png)
  message(FATAL_ERROR "hart-demo --orbit 3 recorded a fourth frame")
endif()
foreach(i 0000 0001 0002)
  execute_process(COMMAND ${IMGDIFF} ${OUT_DIR}/demo_${i}.png ${OUT_DIR}/render_${i}.png --diff-out ${OUT_DIR}/diff_${i}.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "frame ${i}, demo vs render: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "frame ${i}: demo_${i}.png differs from render_${i}.png (${out}${err})")
  endif()
endforeach()
