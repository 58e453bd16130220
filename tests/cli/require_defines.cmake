# For the cmake -P scripts the tests run: hart_require_defines([NON_EMPTY] VAR ...) stops the script
# with "<script>.cmake: -DVAR=... is required" unless every VAR is defined (and, with NON_EMPTY,
# not empty), so a test wired up wrong fails saying which -D it lacks.
function(hart_require_defines)
  cmake_parse_arguments(PARSE_ARGV 0 arg "NON_EMPTY" "" "")
  get_filename_component(script "${CMAKE_SCRIPT_MODE_FILE}" NAME)
  foreach(var IN LISTS arg_UNPARSED_ARGUMENTS)
    if(NOT DEFINED ${var} OR (arg_NON_EMPTY AND "${${var}}" STREQUAL ""))
      message(FATAL_ERROR "${script}: -D${var}=... is required")
    endif()
  endforeach()
endfunction()
