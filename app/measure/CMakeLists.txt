# hart_measure: what the device counted and timed, summarized and written.
add_library(hart_measure STATIC bench_report.cpp bench_results.cpp color_legend.cpp cost_heatmap.cpp cost_summary.cpp frame_statistics.cpp)
target_link_libraries(hart_measure PUBLIC hart_util hart_shaders PRIVATE hart_warnings)
