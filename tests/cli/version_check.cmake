# `hart --version` (and hart-demo's) must name the commit the source tree is at: the commit is
# taken at build time, so a build of a later commit does not report the one cmake last ran at.
# -DEXE=the executable -DSOURCE_DIR=the checkout. Outside a git checkout it must say "unknown".
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
hart_require_defines(NON_EMPTY EXE SOURCE_DIR)
execute_process(COMMAND ${EXE} --version OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${EXE} --version: exit ${status}")
endif()
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT commit)
  set(commit unknown)
endif()
if(NOT version MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+ \\(${commit}(-dirty)?\\)$")
  message(FATAL_ERROR "${EXE} --version printed \"${version}\"; expected \"VERSION (${commit})\", the source's commit")
endif()
