# hart_abs_difference(OUT A B): |A - B| of two integers into OUT, for the hit-pixel checks of
# render_and_compare.cmake and default_vs_brute.cmake.
function(hart_abs_difference out a b)
  math(EXPR difference "${a} - ${b}")
  if(difference LESS 0)
    math(EXPR difference "-${difference}")
  endif()
  set(${out} ${difference} PARENT_SCOPE)
endfunction()
