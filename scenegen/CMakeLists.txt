# hart-scenegen: writes the paper's scenes and random scenes as scene files, and imports
# LipschitzPruning's.
add_library(hart_scenegen STATIC lp_import.cpp paper_scenes.cpp random_scene.cpp)

target_link_libraries(hart_scenegen PUBLIC hart_scene PRIVATE hart_warnings)

add_executable(hart-scenegen scenegen_main.cpp)
target_link_libraries(hart-scenegen PRIVATE hart_scenegen CLI11::CLI11 hart_warnings)
set_target_properties(hart-scenegen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
