# hart_render: a prepared scene traced into an image: pipelines, the frame, and the settings that
# choose them.
add_library(hart_render STATIC
  auto_bounds.cpp camera.cpp camera_orbit.cpp renderer.cpp scene_buffers.cpp scene_probe.cpp scene_setup.cpp storage_chunks.cpp tile_bands.cpp
  trace_pipeline.cpp)
target_link_libraries(hart_render PUBLIC hart_accel PRIVATE hart_warnings)
