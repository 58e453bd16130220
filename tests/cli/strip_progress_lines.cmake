# A step that takes over a second (the first frame's pipeline compiles, on a loaded machine or
# under the sanitizers) announces itself on stderr first (app/util/slow_step.h): "hart: STEP ..."
# and "hart: STEP: done in T s". Tests of what a run says take those lines off its front first:
#   hart_strip_progress_lines(<out var> "<stderr>")
function(hart_strip_progress_lines out text)
  while(text MATCHES "^hart[a-z-]*: [^\n]*( \\.\\.\\.|: done in [0-9.]+ s)\n")
    string(FIND "${text}" "\n" lineEnd) # REGEX REPLACE would apply ^ again after each match
    math(EXPR lineEnd "${lineEnd} + 1")
    string(SUBSTRING "${text}" ${lineEnd} -1 text)
  endwhile()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
