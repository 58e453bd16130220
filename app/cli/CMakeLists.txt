# hart_cli: the hart command's subcommands (render, bench), a library so the tests call them too.
add_library(hart_cli STATIC bench_command.cpp bench_compare.cpp bench_plan.cpp bench_plots.cpp bench_progress.cpp bench_resume.cpp csg_pruning_json.cpp
                            render_command.cpp render_shots.cpp)
target_link_libraries(hart_cli PUBLIC hart_render hart_measure hart_scenegen CLI11::CLI11 PRIVATE hart_warnings Threads::Threads)
# hart bench runs tools/bench_report.py for its plots: the one of the checkout hart is built from.
target_compile_definitions(hart_cli PRIVATE HART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hart hart_main.cpp)
target_link_libraries(hart PRIVATE hart_cli hart_warnings)
set_target_properties(hart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
