# `hart render SCENE --stats -`: stdout is the statistics JSON and nothing else, so that it pipes
# into jq; the success line goes to stderr; no file named "-" is written.
#   cmake -DHART=<exe> -DSCENE=<scene.json> -DOUT_DIR=<dir> -P stats_to_stdout.cmake
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/strip_progress_lines.cmake)
hart_require_defines(NON_EMPTY HART SCENE OUT_DIR)
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
execute_process(COMMAND "${HART}" render "${SCENE}" --width 16 --height 16 --out out.png --stats -
                WORKING_DIRECTORY "${OUT_DIR}" RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
hart_strip_progress_lines(stderr "${stderr}") # a slow first frame's progress lines come first
set(failures "")
if(NOT status EQUAL 0)
  string(APPEND failures "\n  exit status ${status}")
endif()
string(JSON hit_pixels ERROR_VARIABLE json_error GET "${stdout}" hit_pixels)
if(json_error)
  string(APPEND failures "\n  stdout is not the statistics JSON: ${json_error}")
endif()
if(NOT stderr MATCHES "^hart render: wrote out.png and statistics to stdout: ")
  string(APPEND failures "\n  stderr does not hold the success line")
endif()
if(EXISTS "${OUT_DIR}/-" OR NOT EXISTS "${OUT_DIR}/out.png")
  string(APPEND failures "\n  expected out.png and no file named -")
endif()
if(failures)
  message(FATAL_ERROR "hart render --stats -:${failures}\n--- stdout ---\n${stdout}--- stderr ---\n${stderr}")
endif()
