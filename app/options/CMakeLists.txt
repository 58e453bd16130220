# hart_options: every option's values, names and help in one table each, and the flags that
# hart render and hart-demo share.
add_library(hart_options STATIC shared_flags.cpp)
target_link_libraries(hart_options PUBLIC hart_util hart_shaders CLI11::CLI11 PRIVATE hart_warnings)
