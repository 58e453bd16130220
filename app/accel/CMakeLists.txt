# hart_accel: per-object bounds and the BVH, and the device probes the bounds are checked with.
add_library(hart_accel STATIC bvh_builder.cpp csg_motion.cpp csg_program.cpp csg_pruning.cpp distance_probe.cpp numerical_bounds.cpp object_bounds.cpp object_layout.cpp scene_gpu.cpp)
target_link_libraries(hart_accel PUBLIC hart_scene hart_gpu PRIVATE hart_warnings Threads::Threads)
