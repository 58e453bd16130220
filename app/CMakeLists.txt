# The renderer, one static library per layer. Each folder's README.md says what it owns and what it
# may use; dependencies point one way (util and gpu at the bottom, cli and demo at the top), and
# tests/layering_check.py fails when a file includes a header of a layer above its own.

# hart_common: what every layer shares: the include roots (so includes name their folder,
# "scene/scene.h", "shaders/gpu_types.h") and the compile definitions the Vulkan and GLM headers need.
add_library(hart_common INTERFACE)
target_include_directories(hart_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(hart_common INTERFACE
  VULKAN_HPP_NO_CONSTRUCTORS         # C++20 designated initializers for Vulkan structs
  VULKAN_HPP_NO_STRUCT_SETTERS
  GLM_FORCE_DEPTH_ZERO_TO_ONE
  HART_VERSION="${PROJECT_VERSION}")

add_subdirectory(util)
add_subdirectory(options)
add_subdirectory(gpu)
add_subdirectory(scene)
add_subdirectory(measure)
add_subdirectory(accel)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(demo)
