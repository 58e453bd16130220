# hart_gpu: the Vulkan plumbing every pass stands on.
add_library(hart_gpu STATIC
  device_selection.cpp fault_injection.cpp gpu_buffer.cpp gpu_context.cpp image_barrier.cpp render_target.cpp
  pipeline_store.cpp timestamp_pool.cpp)
target_link_libraries(hart_gpu PUBLIC hart_util Vulkan::Vulkan PRIVATE hart_warnings)
