# The image codec (OpenImageIO, some 250 shared libraries) loads with the first image, not at start
# (app/util/image_codec.h): `--version` of every executable must not load libOpenImageIO, and a
# render that writes a PNG must, so the check cannot pass by the loader printing nothing.
# -DEXES=hart;hart-demo;... -DHART=hart -DSCENE=a small scene -DOUT_DIR=where the PNG goes.
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
hart_require_defines(NON_EMPTY EXES HART SCENE OUT_DIR)

# LD_DEBUG=libs: the dynamic loader names every library it loads, on stderr.
foreach(exe IN LISTS EXES)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${exe} --version
                  OUTPUT_QUIET ERROR_VARIABLE loaded RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${exe} --version: exit ${status}")
  endif()
  if(loaded MATCHES "libOpenImageIO")
    message(FATAL_ERROR "${exe} --version loaded OpenImageIO: something links it again instead of loading libhart_image_codec.so on demand")
  endif()
endforeach()

file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${HART} render ${SCENE} --width 16 --height 16 --out ${OUT_DIR}/image.png
                OUTPUT_QUIET ERROR_VARIABLE loaded RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT EXISTS ${OUT_DIR}/image.png)
  message(FATAL_ERROR "hart render ${SCENE} --out ${OUT_DIR}/image.png: exit ${status}, no image")
endif()
if(NOT loaded MATCHES "libhart_image_codec[.]so" OR NOT loaded MATCHES "libOpenImageIO")
  message(FATAL_ERROR "hart render wrote a PNG, but the loader did not report loading libhart_image_codec.so and OpenImageIO")
endif()
