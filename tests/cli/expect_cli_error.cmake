# Runs `hart render SCENE --out ... --stats ...` and checks that it refuses the scene the way the
# CLI contract says: exit status 1, exactly one line on stderr (after any progress lines of slow
# steps), "hart: " then a message holding
# EXPECTED, and no file left in OUT_DIR (neither output, nor a temporary from an atomic write).
#   cmake -DHART=<exe> -DSCENE=<scene.json> -DEXPECTED=<fragment> -DOUT_DIR=<dir> -P expect_cli_error.cmake
# Optional: -DEXTRA_ARGS=a|b|c (more arguments for hart render, '|'-separated) and
# -DEXPECTED_STATUS=N (default 1; flag errors exit 2).
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/strip_progress_lines.cmake)
hart_require_defines(NON_EMPTY HART SCENE OUT_DIR)
if("${EXPECTED}" STREQUAL "")
  message(FATAL_ERROR "no expected message for ${SCENE}: add a line to tests/scenes/bad/expected_errors.txt")
endif()

if(NOT DEFINED EXPECTED_STATUS)
  set(EXPECTED_STATUS 1)
endif()
string(REPLACE "|" ";" extra_args "${EXTRA_ARGS}")

file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
execute_process(
  COMMAND "${HART}" render "${SCENE}" --out "${OUT_DIR}/out.png" --stats "${OUT_DIR}/out.json" ${extra_args}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE stdout
  ERROR_VARIABLE stderr)

# Progress lines of slow steps come before the refusal and are not part of it.
hart_strip_progress_lines(refusal "${stderr}")

set(failures "")
if(NOT status STREQUAL "${EXPECTED_STATUS}")
  string(APPEND failures "\n  exit status is '${status}', expected ${EXPECTED_STATUS}")
endif()
# One line: text, then a single newline at the very end.
string(REGEX REPLACE "\n$" "" firstLine "${refusal}")
string(FIND "${firstLine}" "\n" newlineAt)
if(firstLine STREQUAL "" OR NOT newlineAt EQUAL -1 OR firstLine STREQUAL refusal)
  string(APPEND failures "\n  stderr is not exactly one newline-terminated line")
endif()
if(NOT firstLine MATCHES "^hart: ")
  string(APPEND failures "\n  stderr does not start with 'hart: '")
endif()
string(FIND "${firstLine}" "${EXPECTED}" expectedAt)
if(expectedAt EQUAL -1)
  string(APPEND failures "\n  stderr does not contain: ${EXPECTED}")
endif()
file(GLOB leftovers LIST_DIRECTORIES true "${OUT_DIR}/*" "${OUT_DIR}/.*")
if(leftovers)
  string(APPEND failures "\n  files were written: ${leftovers}")
endif()

if(failures)
  message(FATAL_ERROR "hart render ${SCENE}:${failures}\n--- stderr ---\n${stderr}--- stdout ---\n${stdout}")
endif()
