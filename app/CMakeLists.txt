# hart_cli_support: what every executable, hart-imgdiff included, needs to write files and report
# failures (atomic writes, one-line messages), without the renderer's dependencies.
add_library(hart_cli_support STATIC atomic_file.cpp message_text.cpp)
target_include_directories(hart_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hart_cli_support PRIVATE hart_warnings)

# hart_core: the renderer library every executable uses. hart: the headless CLI.
add_library(hart_core STATIC
  bench_results.cpp
  bvh_builder.cpp
  camera.cpp
  cost_heatmap.cpp
  cost_summary.cpp
  device_selection.cpp
  distance_probe.cpp
  fault_injection.cpp
  frame_statistics.cpp
  gpu_buffer.cpp
  gpu_context.cpp
  image_barrier.cpp
  image_io.cpp
  numerical_bounds.cpp
  object_bounds.cpp
  object_transform.cpp
  primitive_extent.cpp
  primitive_table.cpp
  render_target.cpp
  renderer.cpp
  scene.cpp
  scene_buffers.cpp
  scene_gpu.cpp
  scene_json_read.cpp
  scene_json_write.cpp
  scene_probe.cpp
  auto_bounds.cpp
  build_info.cpp
  scene_setup.cpp
  text_file.cpp
  tile_bands.cpp
  timestamp_pool.cpp
  trace_pipeline.cpp
)
target_include_directories(hart_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The commit is taken at every build, not once at configure time (cmake/write_git_commit.cmake).
add_custom_target(hart_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/write_git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
  COMMENT "Recording the git commit"
  VERBATIM)
add_dependencies(hart_core hart_git_commit)
target_compile_definitions(hart_core PUBLIC
  VULKAN_HPP_NO_CONSTRUCTORS         # C++20 designated initializers for Vulkan structs
  VULKAN_HPP_NO_STRUCT_SETTERS
  GLM_FORCE_DEPTH_ZERO_TO_ONE
  HART_VERSION="${PROJECT_VERSION}")
target_link_libraries(hart_core
  PUBLIC hart_cli_support Vulkan::Vulkan glm::glm nlohmann_json::nlohmann_json hart_shaders
  PRIVATE hart_warnings PkgConfig::OIIO Threads::Threads)

add_executable(hart hart_main.cpp bench_command.cpp bench_compare.cpp bench_plan.cpp render_command.cpp)
target_link_libraries(hart PRIVATE hart_core hart_scenegen CLI11::CLI11 hart_warnings)
set_target_properties(hart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(demo)
