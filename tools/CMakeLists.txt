# hart-imgdiff: the one image comparison used by the tests and by people.
add_library(hart_image_diff STATIC image_diff.cpp)

target_link_libraries(hart_image_diff PUBLIC hart_util PRIVATE hart_warnings)

add_executable(hart-imgdiff imgdiff_main.cpp)
target_link_libraries(hart-imgdiff PRIVATE hart_image_diff CLI11::CLI11 hart_warnings)
set_target_properties(hart-imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
